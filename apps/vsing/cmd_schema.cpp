// `vsing schema`: the scenario's keys as the options structs declare them (config/schema.h), as Markdown key
// tables; `--docs FILE` regenerates FILE's "<!-- schema: NAME -->" blocks, `--check FILE` fails when one is
// stale (docs/scenario.md is generated so, and a test runs the check).
#include <iostream>

#include "command.h"
#include "vsing/config/schema.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_file.h"

namespace vsing::app {
namespace {

// Every key table, in the order docs/scenario.md shows them. A new options struct adds its line here.
std::vector<config::SchemaTable> schema_tables() {
  using config::fields_of;
  std::vector<config::SchemaTable> t;
  return t;
}

struct SchemaCli {
  std::string name, docs, check;
};

void run_schema(const SchemaCli& o) {
  const auto tables = schema_tables();
  if (!o.docs.empty() || !o.check.empty()) {
    const std::string file = o.docs.empty() ? o.check : o.docs;
    protect_input(file);
    config::SchemaBlocks b;
    try {
      b = config::update_schema_blocks(read_input_file(file, std::uintmax_t(16) << 20), tables);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(file, 0, "", e.what());
    }
    if (!o.docs.empty()) {
      write_file_atomic(file, b.text);
      std::cerr << "vsing schema: " << file << ": " << b.stale.size() << " key table(s) regenerated\n";
    } else if (!b.stale.empty() || !b.missing.empty()) {
      std::string what;
      for (const auto& s : b.stale) what += (what.empty() ? "" : ", ") + s + " (stale)";
      for (const auto& s : b.missing) what += (what.empty() ? "" : ", ") + s + " (missing)";
      throw InputError(file, 0, "", "key tables differ from the options' schemas: " + what +
                                        ", expected the text `vsing schema --docs " + file + "` writes");
    }
    return;
  }
  bool found = o.name.empty();
  for (const auto& t : tables) {
    if (!o.name.empty() && t.name != o.name) continue;
    found = true;
    std::cout << "### " << t.name << "\n\n" << config::markdown_table(t.fields, t.prefix) << "\n";
  }
  if (!found) {
    std::string names;
    for (const auto& t : tables) names += (names.empty() ? "" : ", ") + t.name;
    throw InputError("command line", 0, "NAME", "no key table named '" + o.name + "', expected one of " + names);
  }
}

CommandRegistrar reg(90, [](CLI::App& root) {
  auto o = std::make_shared<SchemaCli>();
  auto* sub = root.add_subcommand("schema", "the scenario's keys with their defaults, bounds and meaning (Markdown tables)");
  sub->add_option("name", o->name, "one table (e.g. servo.controller); all when absent");
  sub->add_option("--docs", o->docs, "regenerate the key tables of this Markdown FILE (its <!-- schema: NAME --> blocks)");
  sub->add_option("--check", o->check, "exit 1 when a key table of this Markdown FILE differs from the schemas");
  sub->callback([o] { run_schema(*o); });
});

}  // namespace
}  // namespace vsing::app

// `vsing compare REF NEW`: two maps (PCD, PLY, CSV or directories) or two `vsing eval` CSVs, field by field;
// exits 1 beyond tolerance and prints the worst samples.
#include <cstdio>
#include <iostream>

#include "command.h"
#include "vsing/map/compare.h"

namespace vsing::app {
namespace {

struct CompareCli {
  std::string ref, test;
  double rtol = 1e-9, atol = 1e-12;
  std::vector<std::string> fields;
  std::size_t worst = 10;
};

void run_compare(const CompareCli& o) {
  const auto results = map::compare_paths(o.ref, o.test, o.rtol, o.atol, o.fields, o.worst);
  // Inputs that cannot be compared (other columns, other row counts, a file missing) are a user error, not
  // "DIFFERENT": one line naming both and why, exit 1, before any comparison is printed.
  for (const auto& r : results)
    if (!r.structural.empty()) {
      std::string why = r.structural;  // one line: "the columns differ: A: a,b; B: b,a"
      for (std::size_t p; (p = why.find(":\n  ")) != std::string::npos;) why.replace(p, 4, ": ");
      for (std::size_t p; (p = why.find("\n  ")) != std::string::npos;) why.replace(p, 3, "; ");
      throw InputError(r.test, 0, "", "cannot compare with " + r.ref + ": " + why +
                                          ", expected the same kind of map or evaluation (same columns, same rows)");
    }
  bool ok = true;
  for (const auto& r : results) {
    std::cout << r.ref << " vs " << r.test << ": " << r.rows << " rows, " << r.values << " values, " << r.beyond
              << " beyond |Δ| <= " << o.atol << " + " << o.rtol << "·|ref|; worst excess " << r.worst_excess << "\n";
    for (const auto& m : r.worst) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "  row %zu  %-16s ref %.17g  new %.17g  |Δ| %.3g  (%.3g × tolerance)\n", m.row + 1,
                    m.column.c_str(), m.ref, m.test, std::abs(m.ref - m.test), m.excess);
      std::cout << buf;
    }
    ok = ok && r.ok();
  }
  std::cout << (ok ? "vsing compare: equal within tolerance\n" : "vsing compare: DIFFERENT beyond tolerance\n");
  if (!ok) throw CLI::RuntimeError(1);
}

CommandRegistrar reg(21, [](CLI::App& root) {
  auto o = std::make_shared<CompareCli>();
  auto* sub = root.add_subcommand("compare", "compare two maps or eval CSVs field by field (exit 1 beyond tolerance)");
  sub->add_option("ref", o->ref, "reference: .pcd, .ply, .csv or a directory of maps")->required();
  sub->add_option("new", o->test, "the same kind of file or directory to check")->required();
  sub->add_option("--rtol", o->rtol, "relative tolerance")->check(non_negative_number());
  sub->add_option("--atol", o->atol, "absolute tolerance")->check(non_negative_number());
  sub->add_option("--fields", o->fields, "compare only these columns")->delimiter(',');
  sub->add_option("--worst", o->worst, "how many of the worst samples to print")->check(integer_in(0, 1000000));
  sub->callback([o] { run_compare(*o); });
});

}  // namespace
}  // namespace vsing::app

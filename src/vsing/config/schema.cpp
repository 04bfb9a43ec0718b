// The schema's texts: bounds as messages say them, and the Markdown key tables of docs/scenario.md.
#include "vsing/config/schema.h"

#include <algorithm>
#include <sstream>

namespace vsing::config {

namespace {
// A bound as a scenario writes it: integers in full ("100000", not format_number's shortest "1e+05").
std::string bound_text(double x) {
  if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return format_number(x);
}
}  // namespace

std::string Bounds::text() const {
  const bool below = bounded_below(), above = bounded_above();
  if (below && above)
    return std::string("in ") + (lo_open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) + (hi_open ? ")" : "]");
  if (below) return std::string(lo_open ? "> " : ">= ") + bound_text(lo);
  if (above) return std::string(hi_open ? "< " : "<= ") + bound_text(hi);
  return "";
}

std::string bounds_message(const Bounds& b, double found, bool integer) {
  const std::string what = integer ? "an integer" : "a number";
  const std::string range = b.text();
  return "expected " + (range.empty() ? "a finite number" : what + " " + range) + ", found " + format_number(found);
}

namespace {
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}
}  // namespace

std::string markdown_table(const std::vector<FieldInfo>& fields, const std::string& prefix) {
  std::ostringstream os;
  os << "| key | type | default | allowed | unit | meaning |\n";
  os << "|---|---|---|---|---|---|\n";
  for (const FieldInfo& f : fields) {
    const std::string key = prefix.empty() ? f.path : prefix + "." + f.path;
    const std::string def = f.kind == FieldKind::Section || f.kind == FieldKind::Custom ? "" : "`" + f.default_text + "`";
    os << "| `" << cell(key) << "` | " << cell(f.type) << " | " << cell(def) << " | " << cell(f.allowed) << " | "
       << cell(f.unit) << " | " << cell(f.doc) << " |\n";
  }
  return os.str();
}

SchemaBlocks update_schema_blocks(const std::string& document, const std::vector<SchemaTable>& tables) {
  static const std::string open = "<!-- schema: ", open_end = " -->", close = "<!-- /schema -->";
  SchemaBlocks out;
  std::vector<bool> seen(tables.size(), false);
  std::size_t pos = 0;
  auto line_of = [&](std::size_t at) { return 1 + std::count(document.begin(), document.begin() + static_cast<long>(at), '\n'); };
  while (true) {
    const std::size_t b = document.find(open, pos);
    if (b == std::string::npos) break;
    const std::size_t name_end = document.find(open_end, b + open.size());
    const std::size_t eol = document.find('\n', b);
    if (name_end == std::string::npos || eol == std::string::npos || name_end > eol)
      throw Error("line " + std::to_string(line_of(b)) + ": expected '<!-- schema: NAME -->' on one line");
    const std::string name = document.substr(b + open.size(), name_end - b - open.size());
    const std::size_t e = document.find(close, eol);
    if (e == std::string::npos) throw Error("line " + std::to_string(line_of(b)) + ": the block '" + name + "' has no '" + close + "'");
    std::size_t k = 0;
    while (k < tables.size() && tables[k].name != name) ++k;
    if (k == tables.size()) throw Error("line " + std::to_string(line_of(b)) + ": no key table named '" + name + "'");
    seen[k] = true;
    const std::string fresh = markdown_table(tables[k].fields, tables[k].prefix);
    if (document.compare(eol + 1, e - eol - 1, fresh) != 0) out.stale.push_back(name);
    out.text += document.substr(pos, eol + 1 - pos) + fresh;
    pos = e;
  }
  out.text += document.substr(pos);
  for (std::size_t k = 0; k < tables.size(); ++k)
    if (!seen[k]) out.missing.push_back(tables[k].name);
  return out;
}

}  // namespace vsing::config

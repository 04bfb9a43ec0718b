// The schema's texts: bounds as messages say them, and the Markdown key tables of docs/scenario.md.
#include "vsing/config/schema.h"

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

}  // namespace vsing::config

// Input errors with their location.
#include "vsing/io/input_error.h"

namespace vsing {

namespace {
// A message part cut to at most `max_bytes` at a UTF-8 character boundary, "…" appended when cut: a 1.3 MB
// header or cell quoted in a message stays one readable line (a path or a field name: 512 bytes; the message:
// 2000). file() and field() keep the whole text (callers compare them); what() and message() are clipped.
constexpr std::size_t kMaxName = 512, kMaxMessage = 2000;
std::string clip_text(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // not inside a character
  return text.substr(0, end) + "\u2026";
}

std::string format(const std::string& file, int line, const std::string& field, const std::string& message) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!field.empty()) s += "'" + field + "': ";
  return s + message;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string message)
    : Error(format(clip_text(file, kMaxName), line, clip_text(field, kMaxName), clip_text(message, kMaxMessage))),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(clip_text(message, kMaxMessage)),
      line_(line) {}

}  // namespace vsing

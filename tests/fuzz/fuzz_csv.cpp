// Fuzz target: the strict CSV table (header, cells, numbers) with BOM, CRLF, NUL bytes and odd cells.
#include "fuzz_util.h"
#include "vsing/io/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vsing::CsvTable t = vsing::CsvTable::parse(vsing::fuzz::text(data, size), "fuzz.csv");
    for (std::size_t r = 0; r < t.rows(); ++r)
      for (std::size_t c = 0; c < t.header().size(); ++c) {
        try {
          (void)t.number(r, static_cast<int>(c));
        } catch (const vsing::InputError&) {
        }
      }
    (void)t.find("X");
  } catch (const vsing::InputError&) {
  }
  return 0;
}

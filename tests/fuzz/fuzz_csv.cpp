// Fuzz target: the strict CSV table (header, cells, numbers) with BOM, CRLF, NUL bytes and odd cells.
#include "fuzz_util.h"
#include "vsing/io/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vsing::CsvTable t = vsing::CsvTable::parse(vsing::fuzz::text(data, size), "fuzz.csv");
    // The first cells only: each bad cell costs an exception, and thousands of them per input would spend
    // the fuzzer's time unwinding instead of exploring.
    std::size_t budget = 256;
    for (std::size_t r = 0; r < t.rows() && budget; ++r)
      for (std::size_t c = 0; c < t.header().size() && budget; ++c, --budget) {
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

// Tests of vsing/io/memory_budget: sizes for messages, the $VSING_MEMORY_LIMIT parser and the refusal.
#include "vsing/io/memory_budget.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

#include "vsing/io/input_error.h"

using namespace vsing;

namespace {

// Sets $VSING_MEMORY_LIMIT for one scope (unset when `value` is empty), restoring what was there.
class LimitEnv {
 public:
  explicit LimitEnv(const std::string& value) {
    if (const char* e = std::getenv("VSING_MEMORY_LIMIT")) old_ = e;
    if (value.empty()) ::unsetenv("VSING_MEMORY_LIMIT");
    else ::setenv("VSING_MEMORY_LIMIT", value.c_str(), 1);
  }
  ~LimitEnv() {
    if (old_) ::setenv("VSING_MEMORY_LIMIT", old_->c_str(), 1);
    else ::unsetenv("VSING_MEMORY_LIMIT");
  }

 private:
  std::optional<std::string> old_;
};

double physical_memory() { return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE)); }

}  // namespace

TEST(MemoryBudget, HumanBytesUsesPowersOfAThousand) {
  EXPECT_EQ(human_bytes(0), "0 B");
  EXPECT_EQ(human_bytes(999), "999 B");
  EXPECT_EQ(human_bytes(1000), "1.0 kB");
  EXPECT_EQ(human_bytes(256e3), "256.0 kB");
  EXPECT_EQ(human_bytes(13.4e6), "13.4 MB");
  EXPECT_EQ(human_bytes(28.9e9), "28.9 GB");
  EXPECT_EQ(human_bytes(4.928e12), "4.9 TB");
  EXPECT_EQ(human_bytes(1e21), "1000.0 EB");  // the largest unit keeps counting
}

TEST(MemoryBudget, TheLimitIsPhysicalMemoryLoweredByTheEnvironment) {
  {
    LimitEnv none("");
    EXPECT_DOUBLE_EQ(memory_limit(), physical_memory());
  }
  {
    LimitEnv two("2G");
    EXPECT_DOUBLE_EQ(memory_limit(), 2e9);
  }
  for (const auto& [text, bytes] : {std::pair<const char*, double>{"500M", 500e6}, {"64k", 64e3}, {"64K", 64e3},
                                    {"1000000", 1e6}, {"1.5g", 1.5e9}, {"0.001T", 1e9}}) {
    LimitEnv e(text);
    EXPECT_DOUBLE_EQ(memory_limit(), bytes) << text;
  }
  {
    LimitEnv big("1000T");  // more than the machine: the machine's memory stays the limit
    EXPECT_DOUBLE_EQ(memory_limit(), physical_memory());
  }
}

TEST(MemoryBudget, AMalformedLimitNamesTheVariable) {
  for (const char* bad : {"lots", "2GB", "G", "-1G", "0", "nan", "inf", "1e400"}) {
    LimitEnv e(bad);
    try {
      memory_limit();
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& err) {
      EXPECT_EQ(err.field(), "VSING_MEMORY_LIMIT") << bad;
      EXPECT_EQ(err.message(), std::string("found '") + bad + "', expected a size such as 2G, 500M or 1000000") << bad;
    }
  }
}

TEST(MemoryBudget, ARequestBeyondTheLimitIsRefusedWithTheEstimate) {
  LimitEnv e("1M");
  EXPECT_NO_THROW(check_memory("s.yaml", "x", 1e6, "all of it", "x <= 1"));  // exactly the limit fits
  try {
    check_memory("s.yaml", "temporal.monte_carlo", 5.44e6, "10000 runs x 10 steps", "temporal.monte_carlo <= 1838");
    ADD_FAILURE() << "5.44 MB fitted in 1 MB";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), "s.yaml");
    EXPECT_EQ(err.field(), "temporal.monte_carlo");
    EXPECT_EQ(err.message(), "needs about 5.4 MB of memory (10000 runs x 10 steps) but 1.0 MB are available, "
                             "expected temporal.monte_carlo <= 1838");
  }
  // An estimate that overflowed to inf or NaN is refused, never taken for "small".
  EXPECT_THROW(check_memory("w", "f", std::numeric_limits<double>::infinity(), "", ""), InputError);
  EXPECT_THROW(check_memory("w", "f", std::numeric_limits<double>::quiet_NaN(), "", ""), InputError);
}

// The cancel token: set by one thread, seen by another's loop; scopes nest and restore.
#include "vsing/core/cancel.h"

#include <gtest/gtest.h>

#include <thread>

namespace vsing {
namespace {

TEST(Cancel, NoTokenNeverCancels) {
  EXPECT_EQ(current_cancel_token(), nullptr);
  EXPECT_NO_THROW(throw_if_cancelled());
  EXPECT_NO_THROW(throw_if_cancelled(nullptr));
}

TEST(Cancel, ScopesNestAndRestore) {
  CancelToken a, b;
  {
    CancelScope sa(&a);
    EXPECT_EQ(current_cancel_token(), &a);
    {
      CancelScope sb(&b);
      EXPECT_EQ(current_cancel_token(), &b);
    }
    EXPECT_EQ(current_cancel_token(), &a);
    // A token is per thread: another thread sees none.
    const CancelToken* other = &a;
    std::thread([&] { other = current_cancel_token(); }).join();
    EXPECT_EQ(other, nullptr);
  }
  EXPECT_EQ(current_cancel_token(), nullptr);
}

TEST(Cancel, AnotherThreadStopsAPollingLoop) {
  CancelToken tok;
  bool cancelled = false;
  std::thread worker([&] {
    CancelScope s(&tok);
    try {
      for (;;) throw_if_cancelled();  // endless unless the token stops it
    } catch (const Cancelled&) {
      cancelled = true;
    }
  });
  while (!tok.requested()) tok.request();
  worker.join();
  EXPECT_TRUE(cancelled);
  // Once set, a token stays set: every later poll throws.
  CancelScope s(&tok);
  EXPECT_THROW(throw_if_cancelled(), Cancelled);
  EXPECT_STREQ(Cancelled().what(), "cancelled");
}

}  // namespace
}  // namespace vsing

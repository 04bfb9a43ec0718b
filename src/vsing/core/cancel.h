// Cooperative cancellation of long computations: a token that another thread sets, polled by the library's
// long loops (evaluation blocks, sweep blocks, campaign runs, servo steps, temporal phases and Monte Carlo
// runs), which then stop by throwing Cancelled. The library knows nothing of who sets it (the Python module
// sets it when Ctrl-C arrives while a call runs).
#pragma once

#include <atomic>
#include <exception>

namespace vsing {

/// Thrown by a long loop whose cancel token was set. Not an vsing::Error on purpose: a handler that turns the
/// library's errors into messages (`catch (const Error&)`) must not turn a cancellation into one.
class Cancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled"; }
};

/// A flag set once (by any thread) and read by the computation's threads.
class CancelToken {
 public:
  void request() noexcept { flag_.store(true, std::memory_order_relaxed); }
  bool requested() const noexcept { return flag_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

/// Makes `token` the calling thread's cancel token for the scope's lifetime (the previous one is restored).
class CancelScope {
 public:
  explicit CancelScope(const CancelToken* token) noexcept;
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const CancelToken* previous_;
};

/// The calling thread's token (nullptr: none, nothing cancels). A loop that hands work to other threads (a TBB
/// worker has no token of its own) takes it on the calling thread and polls that pointer, or installs it in
/// each task with a CancelScope so that the functions the task calls poll it too.
const CancelToken* current_cancel_token() noexcept;

/// Throws Cancelled when `token` is set (a null token never is).
inline void throw_if_cancelled(const CancelToken* token) {
  if (token && token->requested()) throw Cancelled();
}
/// throw_if_cancelled(current_cancel_token()).
inline void throw_if_cancelled() { throw_if_cancelled(current_cancel_token()); }

}  // namespace vsing

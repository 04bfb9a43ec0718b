// The calling thread's cancel token.
#include "vsing/core/cancel.h"

namespace vsing {

namespace {
thread_local const CancelToken* t_token = nullptr;
}

CancelScope::CancelScope(const CancelToken* token) noexcept : previous_(t_token) { t_token = token; }
CancelScope::~CancelScope() { t_token = previous_; }

const CancelToken* current_cancel_token() noexcept { return t_token; }

}  // namespace vsing

#include "softafford/interrupt.hpp"

#include <atomic>

namespace softafford {
namespace {

std::atomic<bool> g_interrupt{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

}  // namespace

bool interruptRequested() noexcept {
  return g_interrupt.load(std::memory_order_relaxed);
}

void requestInterrupt() noexcept {
  g_interrupt.store(true, std::memory_order_relaxed);
}

void clearInterrupt() noexcept {
  g_interrupt.store(false, std::memory_order_relaxed);
}

Interrupted::Interrupted(const std::string& where) : RuntimeFault(where + ": interrupted") {}
Interrupted::~Interrupted() = default;

}  // namespace softafford

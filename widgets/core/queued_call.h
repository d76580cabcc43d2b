#pragma once
// PostQueued(context, fn): runs fn on context's thread, later, through Qt's event queue (a queued
// call); dropped if context is destroyed first. Every hand-off from a worker thread to the UI
// thread goes through here (DESIGN.md, convention 8). Qt is not built with ThreadSanitizer, so TSan
// cannot see the event queue's lock that orders what the worker wrote before posting against what
// the UI thread reads after the call arrives; in the TSan tree each call says so explicitly
// (released when posted and when run, acquired on arrival and before its captures go). Elsewhere
// it is exactly QMetaObject::invokeMethod(context, fn, Qt::QueuedConnection).
#include <QMetaObject>
#include <QObject>
#include <type_traits>
#include <utility>

#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace sv::widgets {

#if defined(__SANITIZE_THREAD__)
namespace detail {
// The posted call in the TSan tree. The object's own address is the hand-off's: each construction
// releases last, so the copy Qt makes inside invokeMethod is whole before the release; the call and
// the destructor acquire first (also when the call is dropped, undelivered, with its context).
// The call releases again when it returns: the poster may hold the last reference and destroy the
// call after it ran on the other thread. Computing `this` reads no memory, so the acquire itself
// is not a racing read.
template <typename Fn>
struct OrderedCall {
  Fn fn;
  explicit OrderedCall(Fn f) : fn(std::move(f)) { __tsan_release(this); }
  OrderedCall(OrderedCall&& other) noexcept : fn(std::move(other.fn)) { __tsan_release(this); }
  OrderedCall(const OrderedCall& other) : fn(other.fn) { __tsan_release(this); }
  ~OrderedCall() { __tsan_acquire(this); }
  void operator()() {
    __tsan_acquire(this);
    fn();
    __tsan_release(this);
  }
};
}  // namespace detail
#endif

template <typename Fn>
void PostQueued(QObject* context, Fn&& fn) {
#if defined(__SANITIZE_THREAD__)
  QMetaObject::invokeMethod(context, detail::OrderedCall<std::decay_t<Fn>>(std::forward<Fn>(fn)), Qt::QueuedConnection);
#else
  QMetaObject::invokeMethod(context, std::forward<Fn>(fn), Qt::QueuedConnection);
#endif
}

}  // namespace sv::widgets

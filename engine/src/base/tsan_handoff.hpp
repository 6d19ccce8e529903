// Private to the engine: the happens-before edges of a TBB parallel_for,
// told to ThreadSanitizer. Debian's libtbb is not instrumented, so TSan
// sees neither the hand-off of work to a worker (what the caller wrote
// before the loop) nor the join (what a worker wrote, read after the loop)
// and reports both as races. A TsanHandoff around each parallel_for states
// them: the caller releases before the loop, each body acquires on entry
// and releases on exit, the caller acquires after the loop. Without
// ThreadSanitizer every call is empty. (TBB's own task fields, raced the
// same way inside its headers, are suppressed by scripts/tsan.supp.)
#pragma once

#if defined(__SANITIZE_THREAD__)
#define RBFNAV_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RBFNAV_TSAN 1
#endif
#endif

#ifdef RBFNAV_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace rbfnav::detail {

class TsanHandoff {
 public:
  /// The caller, before the loop: what it wrote is visible to every body.
  void before_loop() { release(&to_bodies_); }
  /// A body, first: sees what the caller wrote.
  void enter_body() { acquire(&to_bodies_); }
  /// A body, last: what it wrote is visible to the caller after the loop.
  void leave_body() { release(&to_caller_); }
  /// The caller, after the loop: sees what every body wrote.
  void after_loop() { acquire(&to_caller_); }

 private:
  // Two edges, so that no body is ordered after another (a race between
  // two bodies stays a race to TSan, as TBB orders them in no way).
#ifdef RBFNAV_TSAN
  static void release(char* token) { __tsan_release(token); }
  static void acquire(char* token) { __tsan_acquire(token); }
#else
  static void release(char*) {}
  static void acquire(char*) {}
#endif
  char to_bodies_ = 0;  // their addresses name the edges
  char to_caller_ = 0;
};

}  // namespace rbfnav::detail

#pragma once
// The object behind polycone.Cone: a Cone and the lock that makes its lazy cache safe to
// share between Python threads.
//
// polycone::Cone computes its missing form on first use and caches it, which is not safe
// while two threads fill it (cone.hpp). Here every call that may compute (a form, a decision,
// an operation) releases the GIL, then takes this object's mutex, so that the other Python
// threads run meanwhile and a second caller waits for the first one's answer instead of
// racing it. The rule that keeps it free of deadlock: the mutex is only ever waited for
// without the GIL, and the code under the mutex never takes the GIL.
//
// Once a minimal form is computed it never changes again (Cone::span() and face() only
// assign the form they compute, or the other when it was missing), so a form marked ready
// is read without the mutex.
#include <pybind11/pybind11.h>

#include <atomic>
#include <mutex>
#include <utility>

#include "polycone/cone/cone.hpp"

namespace polycone::python {

namespace py = pybind11;

class ConeObject {
 public:
  explicit ConeObject(Cone cone) : cone_(std::move(cone)) {}
  ConeObject(const ConeObject&) = delete;
  ConeObject& operator=(const ConeObject&) = delete;

  std::size_t dim() const noexcept { return cone_.ambient_dim(); }

  /// The minimal forms, computed without the GIL on first use. Call with the GIL held.
  const SpanForm& span() {
    if (!span_ready_.load(std::memory_order_acquire)) {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      cone_.span();
      span_ready_.store(true, std::memory_order_release);
    }
    return *cone_.stored_span();
  }
  const FaceForm& face() {
    if (!face_ready_.load(std::memory_order_acquire)) {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      cone_.face();
      face_ready_.store(true, std::memory_order_release);
    }
    return *cone_.stored_face();
  }

  /// Runs f(const Cone&) without the GIL and with the mutex: f may fill the cache, and must
  /// not touch Python. Call with the GIL held.
  template <class F>
  auto compute(F&& f) {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    return f(static_cast<const Cone&>(cone_));
  }

  /// The same over two cones (the same object twice is locked once).
  template <class F>
  static auto compute(ConeObject& a, ConeObject& b, F&& f) {
    py::gil_scoped_release release;
    if (&a == &b) {
      const std::lock_guard<std::mutex> lock(a.mutex_);
      return f(static_cast<const Cone&>(a.cone_), static_cast<const Cone&>(b.cone_));
    }
    const std::scoped_lock lock(a.mutex_, b.mutex_);
    return f(static_cast<const Cone&>(a.cone_), static_cast<const Cone&>(b.cone_));
  }

  /// A copy of the cone (its cache included), for results that hold cones of their own.
  Cone copy() {
    return compute([](const Cone& c) { return c; });
  }

  /// The forms held now, without computing: safe under the mutex only, so copied.
  std::pair<std::optional<FaceForm>, std::optional<SpanForm>> stored() {
    return compute([](const Cone& c) {
      std::pair<std::optional<FaceForm>, std::optional<SpanForm>> out;
      if (c.stored_face()) out.first = *c.stored_face();
      if (c.stored_span()) out.second = *c.stored_span();
      return out;
    });
  }

 private:
  std::mutex mutex_;
  Cone cone_;
  std::atomic<bool> span_ready_{false};
  std::atomic<bool> face_ready_{false};
};

}  // namespace polycone::python

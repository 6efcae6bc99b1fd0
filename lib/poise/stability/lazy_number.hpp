#pragma once
// An exact number (Epeck FT) given by an enclosing interval and a function computing its exact value on
// GMP rationals when a predicate or an output needs it. A result computed from plain interval data stays a
// certified exact value without building one lazy node per arithmetic operation (each a heap allocation):
// one node per result, the rationals computed only when the interval cannot decide.

#include <functional>
#include <type_traits>
#include <utility>

#include <CGAL/Interval_nt.h>
#include <CGAL/Lazy_exact_nt.h>

#include "poise/geom/kernel.hpp"

namespace poise::stability::detail {

using ExactFn = std::function<geom::FT::ET()>;

struct LazyFnRep final : CGAL::Lazy_exact_nt_rep<geom::FT::ET> {
  using Base = CGAL::Lazy_exact_nt_rep<geom::FT::ET>;
  mutable ExactFn f;  // released once the exact value is known (it may hold handles to other lazy numbers)
  LazyFnRep(const CGAL::Interval_nt<false>& approx, ExactFn fn) : Base(approx), f(std::move(fn)) {}
  void update_exact() const override {
    auto* pet = new typename Base::Indirect(f());
    if (!this->approx().is_point()) {
      this->set_at(pet);
    }
    this->set_ptr(pet);
    f = nullptr;
  }
};

/// \pre `approx` encloses the value `exact()` returns (computed with outward rounding).
inline geom::FT lazy_number(const CGAL::Interval_nt<false>& approx, ExactFn exact) {
  return geom::FT(new LazyFnRep(approx, std::move(exact)));
}

/// x = 0, decided on the interval when it can be. CGAL::is_zero on a lazy number (CGAL 5.5) always evaluates
/// the exact value, the whole DAG; CGAL::sign is filtered. Other types go to CGAL::is_zero.
inline bool is_zero(const geom::FT& x) { return CGAL::sign(x) == CGAL::ZERO; }
template <class T, std::enable_if_t<!std::is_same<T, geom::FT>::value, int> = 0>
bool is_zero(const T& x) {
  return CGAL::is_zero(x);
}

}  // namespace poise::stability::detail

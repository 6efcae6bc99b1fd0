// The former start enumeration of the dynamic criterion, kept as a test-only reference: every kept set whose
// normal rows leave a motion (rank ≤ 2), then every stick / slip ±t choice per kept frictional contact — up to
// 3^k patterns per kept set — each decided by the public realize_start.
#include <functional>

#include "poise/stability/exact_rref.hpp"
#include "stability/reference/reference.hpp"

namespace poise::stability::reference {

namespace {

using geom::cross;
using Row = std::vector<FT>;

Row row_at(const Vector2& d, const Point2& C, const Point2& G) { return {d.x(), d.y(), cross(C - G, d)}; }

std::size_t rank_of(std::vector<Row> rows) { return detail::rref(rows, 3).size(); }

}  // namespace

std::vector<DynamicStart> realizable_starts_by_status(const Scene& scene, const Point2& p_WG,
                                                      const InertiaModel& inertia) {
  const std::size_t n = scene.contacts.size();
  std::vector<DynamicStart> out;
  std::vector<std::size_t> kept;
  MotionStart st;
  st.contacts.assign(n, ContactStart::Separates);
  std::function<void(std::size_t)> visit_status = [&](std::size_t k) {
    if (k == kept.size()) {
      std::vector<Row> rows;
      for (std::size_t i : kept) {
        rows.push_back(row_at(scene.contacts[i].n_W, scene.contacts[i].p_WC, p_WG));
        if (st.contacts[i] == ContactStart::Sticks) {
          rows.push_back(row_at(scene.contacts[i].t_W(), scene.contacts[i].p_WC, p_WG));
        }
      }
      if (rank_of(rows) < 3) {
        if (std::optional<DynamicStart> d = realize_start(scene, p_WG, inertia, st)) {
          out.push_back(*d);
        }
      }
      return;
    }
    const std::size_t i = kept[k];
    if (scene.contacts[i].is_frictionless()) {
      st.contacts[i] = ContactStart::Slides;
      visit_status(k + 1);
    } else {
      for (ContactStart o : {ContactStart::Sticks, ContactStart::SlipsPositive, ContactStart::SlipsNegative}) {
        st.contacts[i] = o;
        visit_status(k + 1);
      }
    }
    st.contacts[i] = ContactStart::Separates;
  };
  std::function<void(std::size_t)> visit_kept = [&](std::size_t from) {
    visit_status(0);
    for (std::size_t i = from; i < n; ++i) {
      kept.push_back(i);
      std::vector<Row> rows;
      for (std::size_t j : kept) {
        rows.push_back(row_at(scene.contacts[j].n_W, scene.contacts[j].p_WC, p_WG));
      }
      if (rank_of(rows) <= 2) {
        visit_kept(i + 1);
      }
      kept.pop_back();
    }
  };
  visit_kept(0);
  return out;
}

}  // namespace poise::stability::reference

#pragma once
// Catch2 matchers that certify a design in the user's own test suite (header-only: Catch2 is the user's;
// Catch2 2.x <catch2/catch.hpp> or 3.x <catch2/matchers/catch_matchers.hpp>, whichever is available).
//
//   #include <poise/testing.hpp>
//   REQUIRE_THAT(scene, poise::IsStableAt(poise::cg("0.2", "0.5")));          // one CG, exact
//   REQUIRE_THAT(scene, poise::IsStableOver(poise::cg_box("0.1", "0.3", "0.4", "0.6")));  // every CG of a box
//   REQUIRE_THAT(terrains, poise::AreStableOver(box));                         // every scene of a list
//   REQUIRE_THAT(scene, poise::HasVerdictAt(cg, poise::stability::Stability::Critical));
//
// The verdicts are those of scene-format.md, decided exactly (stability_at, certify); a failure message
// prints poise's verdict and its reason (the lowering motion, or why there is no equilibrium), and for a
// box the exact counterexample CG. Frame W, SI units; CG coordinates are exact rationals (text "0.1" is
// 1/10, "1/3" is a third).

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if __has_include(<catch2/matchers/catch_matchers.hpp>)
#include <catch2/catch_tostring.hpp>
#include <catch2/matchers/catch_matchers.hpp>
namespace poise::testing_detail {
template <class T>
using MatcherBase = Catch::Matchers::MatcherBase<T>;
}
#else
#include <catch2/catch.hpp>
namespace poise::testing_detail {
template <class T>
using MatcherBase = Catch::MatcherBase<T>;
}
#endif

#include "poise/geom/exact_input.hpp"
#include "poise/stability/analysis.hpp"
#include "poise/stability/certify.hpp"
#include "poise/stability/stability_at.hpp"

namespace poise {

namespace testing_detail {

inline geom::FT exact(const std::string& text) {
  std::optional<geom::FT> v = geom::parse_exact(text);
  if (!v) {
    throw std::invalid_argument("poise/testing.hpp: not an exact number: '" + text + "'");
  }
  return *v;
}

inline std::string point_text(const geom::Point2& p) {
  return "(" + geom::to_rational_string(p.x()) + ", " + geom::to_rational_string(p.y()) + ")";
}

inline std::string box_text(const stability::CgBox& b) {
  return "[" + geom::to_rational_string(b.x_min) + ", " + geom::to_rational_string(b.x_max) + "] x [" +
         geom::to_rational_string(b.y_min) + ", " + geom::to_rational_string(b.y_max) + "]";
}

inline std::string certificate_text(const stability::Certificate& c) {
  std::string s = c.certified ? "certified: " : "not certified: ";
  s += c.explanation;
  if (c.counterexample) {
    s += "; counterexample CG " + point_text(c.counterexample->p_WG) + " is " +
         stability::to_string(c.counterexample->stability) + ": " + c.counterexample->reason;
  }
  return s;
}

}  // namespace testing_detail

/// An exact CG position in W [m] from text: cg("0.25", "1/3").
inline geom::Point2 cg(const std::string& x, const std::string& y) {
  return geom::Point2(testing_detail::exact(x), testing_detail::exact(y));
}

/// An exact closed CG box [x_min, x_max] × [y_min, y_max] in W [m] from text (the order of `poise certify
/// --cg-box xmin,ymin,xmax,ymax`).
inline stability::CgBox cg_box(const std::string& x_min, const std::string& y_min, const std::string& x_max,
                               const std::string& y_max) {
  return {testing_detail::exact(x_min), testing_detail::exact(y_min), testing_detail::exact(x_max),
          testing_detail::exact(y_max)};
}

namespace testing_detail {

// the exact content of a scene (every field the analysis reads), as the key of the analysis cache
inline std::string scene_key(const stability::Scene& s) {
  auto q = [](const geom::FT& x) { return geom::to_rational_string(x); };
  auto curve = [&](const stability::Curve& c) {
    return std::to_string(static_cast<int>(c.shape)) + ":" + q(c.rho) + ":" + (c.sigma ? q(*c.sigma) : "-") + ":" +
           (c.sigma_root ? geom::to_exact_string(*c.sigma_root) : "-");
  };
  // the exact points and normals: their rational stand-ins alone would merge scenes that differ
  auto root_point = [](const std::optional<geom::RootPoint>& p) {
    return p ? geom::to_exact_string(p->x) + "," + geom::to_exact_string(p->y) : std::string("-");
  };
  std::string k = q(s.mass) + "|" + q(s.gravity) + "|" + (s.inertia ? q(*s.inertia) : "-");
  for (const stability::Contact& c : s.contacts) {
    k += "|c " + c.id + " " + q(c.p_WC.x()) + " " + q(c.p_WC.y()) + " " + q(c.n_W.x()) + " " + q(c.n_W.y()) + " " +
         q(c.mu) + " " + curve(c.body) + " " + curve(c.ground) + " " + root_point(c.p_root) + " " +
         root_point(c.n_root);
  }
  for (const stability::AppliedForce& f : s.applied) {
    k += "|f " + q(f.f_W.x()) + " " + q(f.f_W.y()) + " " +
         (f.at_cg ? "cg" : q(f.p_WP.x()) + " " + q(f.p_WP.y()) + " " + root_point(f.p_root));
  }
  return k;
}

// One analysis per scene (content), shared by every matcher of the test run: the regions and classifiers
// are computed on the first use and every later query is a classification.
inline std::shared_ptr<const stability::SceneAnalysis> analysis_of(const stability::Scene& scene) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const stability::SceneAnalysis>> cache;
  const std::string key = scene_key(scene);
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) {
      return it->second;
    }
  }
  auto a = std::make_shared<const stability::SceneAnalysis>(stability::analyse(scene));
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(a)).first->second;
}

}  // namespace testing_detail

/// Matches a scene whose verdict at the CG is `want` (exact: the scene's analysis, computed once per scene
/// and shared by every matcher; the full verdict with its reason is computed for the message).
class HasVerdictAtMatcher : public testing_detail::MatcherBase<stability::Scene> {
 public:
  HasVerdictAtMatcher(geom::Point2 p_WG, stability::Stability want) : p_WG_(std::move(p_WG)), want_(want) {}

  bool match(const stability::Scene& scene) const override {
    analysis_ = testing_detail::analysis_of(scene);
    verdict_.reset();
    return analysis_->classify(p_WG_) == want_;
  }

  std::string describe() const override {
    std::string s = "is " + stability::to_string(want_) + " with its CG at " + testing_detail::point_text(p_WG_);
    if (analysis_) {
      if (!verdict_) {
        verdict_ = analysis_->verdict(p_WG_);
      }
      s += " (poise: " + stability::to_string(verdict_->stability) + ": " + verdict_->reason + ")";
    }
    return s;
  }

 private:
  geom::Point2 p_WG_;
  stability::Stability want_;
  mutable std::shared_ptr<const stability::SceneAnalysis> analysis_;
  mutable std::optional<stability::StabilityVerdict> verdict_;
};

/// Matches a scene that is `stable` with its CG at p_WG [m, W].
inline HasVerdictAtMatcher IsStableAt(const geom::Point2& p_WG) {
  return HasVerdictAtMatcher(p_WG, stability::Stability::Stable);
}

/// Matches a scene with the given verdict at p_WG [m, W].
inline HasVerdictAtMatcher HasVerdictAt(const geom::Point2& p_WG, stability::Stability want) {
  return HasVerdictAtMatcher(p_WG, want);
}

/// Matches a scene (Arg = Scene) or a list of terrain variants (Arg = vector<Scene>) that is `stable` for every
/// CG of the closed box (certify, exact).
template <class Arg>
class StableOverMatcher : public testing_detail::MatcherBase<Arg> {
 public:
  StableOverMatcher(stability::CgBox box, const char* subject) : box_(std::move(box)), subject_(subject) {}

  bool match(const Arg& scenes) const override {
    if constexpr (std::is_same<Arg, stability::Scene>::value) {
      certificate_ = stability::certify(scenes, testing_detail::analysis_of(scenes)->region, box_);
    } else {
      certificate_ = stability::certify(
          scenes, box_, [&](std::size_t i) { return testing_detail::analysis_of(scenes[i])->region; });
    }
    return certificate_->certified;
  }

  std::string describe() const override {
    std::string s = std::string(subject_) + " stable for every CG in " + testing_detail::box_text(box_);
    if (certificate_) {
      s += " (poise: " + testing_detail::certificate_text(*certificate_) + ")";
    }
    return s;
  }

 private:
  stability::CgBox box_;
  const char* subject_;
  mutable std::optional<stability::Certificate> certificate_;
};

using IsStableOverMatcher = StableOverMatcher<stability::Scene>;
using AreStableOverMatcher = StableOverMatcher<std::vector<stability::Scene>>;

/// Matches a scene that is `stable` for every CG of the box [m, W].
inline IsStableOverMatcher IsStableOver(const stability::CgBox& box) { return IsStableOverMatcher(box, "is"); }

/// Matches scenes that are all `stable` for every CG of the box [m, W].
inline AreStableOverMatcher AreStableOver(const stability::CgBox& box) {
  return AreStableOverMatcher(box, "are all");
}

}  // namespace poise

namespace Catch {
/// How Catch prints a scene in a failed assertion.
template <>
struct StringMaker<poise::stability::Scene> {
  static std::string convert(const poise::stability::Scene& s) {
    return "scene '" + s.name + "' (" + std::to_string(s.contacts.size()) + " contacts)";
  }
};
template <>
struct StringMaker<std::vector<poise::stability::Scene>> {
  static std::string convert(const std::vector<poise::stability::Scene>& v) {
    std::string out = "{";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += (i ? ", '" : "'") + v[i].name + "'";
    }
    return out + "}";
  }
};
}  // namespace Catch

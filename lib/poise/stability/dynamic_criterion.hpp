#pragma once
// The choice of stability criterion: which lowering motions make a CG `unstable`.

#include <string>

namespace poise::stability {

/// Which lowering motions count.
enum class Criterion {
  Kinematic,  ///< every admissible motion of scene-format.md (the thesis' criterion; the default)
  Dynamic,    ///< a motion lowering the CG at first order counts only if it is dynamically realizable from
              ///< rest (dynamic_realizability.hpp), frictional slips included; first-order neutral motions
              ///< keep the second-order test
};

/// "kinematic", "dynamic".
inline std::string to_string(Criterion c) { return c == Criterion::Dynamic ? "dynamic" : "kinematic"; }

}  // namespace poise::stability

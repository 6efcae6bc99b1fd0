#pragma once
// The long-double stability oracle of oracle_random.cpp (its own gap model of osculating curves, finite
// differences, GLPK equilibrium), callable on contacts given in floating point, for oracles that derive
// the contact data from real curves with their own code (oracle_curves.cpp). Shares nothing with lib/.

#include <string>
#include <vector>

namespace poise_test_oracle {

enum class Side { Corner, Line, Arc };

struct Contact {
  long double cx = 0, cy = 0;  ///< contact point [m]
  long double nx = 0, ny = 1;  ///< unit normal, ground into body
  long double mu = 0;
  Side body = Side::Line, ground = Side::Line;
  long double rho_body = 0, rho_ground = 0;  ///< signed radii along n (scene.hpp convention), Arc only
};

/// A constant applied force besides gravity: at the CG, or at a fixed body point (px, py) [N, m].
struct Force {
  long double fx = 0, fy = 0;
  bool at_cg = false;
  long double px = 0, py = 0;
};

/// "none", "stable", "unstable", "critical", or "skip" (in the declared band; `why` says which).
std::string verdict(long double weight, const std::vector<Contact>& contacts, long double gx, long double gy,
                    std::string* why = nullptr);
/// The same with applied forces.
std::string verdict(long double weight, const std::vector<Contact>& contacts, const std::vector<Force>& forces,
                    long double gx, long double gy, std::string* why = nullptr);

/// Whether the CG is clearly in equilibrium to the oracle (not out, not in its equilibrium band).
bool in_equilibrium(long double weight, const std::vector<Contact>& contacts, long double gx, long double gy);

}  // namespace poise_test_oracle

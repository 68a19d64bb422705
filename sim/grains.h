#pragma once
// Grain data, struct-of-arrays, split into constant model and mutable state
// (the MuJoCo mjModel/mjData split, docs/ARCHITECTURE.md). Index i is the same grain in every array.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rubble::sim {

/// Constant per-grain data, fixed when the scene is built.
struct GrainModel {
  std::vector<double> radius;       ///< R_i [m], length n; 0.4–0.6 small, 0.8–1.2 large
  std::vector<double> mass;         ///< m_i = m* (R_i/R*)^2 [kg], length n (paper §II)
  std::vector<double> invMass;      ///< 1/m_i [1/kg], length n
  std::vector<double> inertia;      ///< J_i = J* m_i R_i^2 / 2 [kg m^2], length n; +inf if frozen
  std::vector<double> invInertia;   ///< 1/J_i [1/(kg m^2)], length n; 0 when rotation is frozen
  std::vector<std::uint8_t> large;  ///< 1 for the large population, 0 for small, length n

  std::size_t size() const { return radius.size(); }
  /// Appends one grain; inertiaScale = J* (may be +inf), massScale = m*.
  void add(double r, bool isLarge, double massScale, double inertiaScale);
};

/// Mutable per-grain state, advanced by the backend every step.
struct GrainState {
  std::vector<double> x, y;    ///< position relative to the centre O [m], length n
  std::vector<double> vx, vy;  ///< velocity [m/s], length n
  std::vector<double> angle;   ///< orientation [rad], accumulated (not wrapped), length n
  std::vector<double> omega;   ///< angular velocity [rad/s], length n
  std::vector<double> fx, fy;  ///< total force at the current positions [N], length n
  std::vector<double> torque;  ///< total torque at the current positions [N m], length n

  std::size_t size() const { return x.size(); }
  /// Resizes every array to n, zero-filled.
  void resize(std::size_t n);
};

/// Bytes the arrays of a model and a state hold (their capacity): memory per grain, benchmarks.
std::size_t memoryBytes(const GrainModel& model, const GrainState& state);

}  // namespace rubble::sim

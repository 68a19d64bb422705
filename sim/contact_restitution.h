#pragma once
// Exact solution of one head-on collision under the linear spring-dashpot normal law
// m_eff δ'' = -k_n δ - γ δ'. Derivation in docs/PHYSICS.md ("Restitution").
// Used to map restitution onto rigid backends and to check the soft backend in tests.

namespace rubble::sim {

/// Outcome of one collision of two grains with effective mass m_eff = m_i m_j / (m_i + m_j).
struct LinearContactSolution {
  double restitution = 1.0;      ///< e = separation speed / approach speed
  double forceDuration = 0.0;    ///< time the normal force acts [s]
  double overlapDuration = 0.0;  ///< time the grains overlap, δ > 0 [s] (>= forceDuration)
};

/// kn [N/m], gamma [kg/s], mEff [kg]; attractive = the dashpot may pull (f_n < 0) while δ > 0.
/// Requires an underdamped contact, γ < 2√(k_n m_eff) (true for every pair of the paper's scene).
LinearContactSolution linearContact(double kn, double gamma, double mEff, bool attractive);

/// Effective mass of a pair [kg].
inline double effectiveMass(double mi, double mj) { return mi * mj / (mi + mj); }

}  // namespace rubble::sim

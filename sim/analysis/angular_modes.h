#pragma once
// Angular segregation of the large grains near the surface (paper Fig. 12: lobes). The paper
// gives no number; rubble defines one here and documents it in docs/OBSERVABLES.md.

#include <array>
#include <cstddef>

#include "sim/grains.h"

namespace rubble::sim {

inline constexpr int kAngularModes = 8;

/// Fourier content of the angular area distribution of the surface-shell large grains.
struct AngularModes {
  std::array<double, kAngularModes + 1> amplitude{};  ///< A_k, k = 1..8 ([0] unused), in [0, 1]
  double noise = 0.0;           ///< amplitude expected from randomly placed grains, √Σw²/Σw
  int dominant = 0;             ///< k with the largest A_k (0 if no grain in the shell)
  double significance = 0.0;    ///< A_dominant / noise
  int lobes = 0;                ///< dominant if significance >= kLobeSignificance, else 0
  std::size_t shellGrains = 0;  ///< large grains in the shell
  double shellRadius = 0.0;     ///< inner radius of the shell [m]
};

/// Threshold on A_k / noise for calling a mode real: for random angles |Σ w e^{ikθ}|² is
/// exponential with mean Σw², so P(A_k > 3 noise) = e^{-9} ≈ 1e-4 per mode.
inline constexpr double kLobeSignificance = 3.0;

/// The shell holds the large grains with r_i > √(1 - α_A) R_eq, where R_eq = √(2 <r²>) with
/// <r²> area-weighted over all grains (the radius of the equivalent uniform disk) and α_A the
/// large-grain area fraction: in a fully segregated pile it is exactly the large-grain ring.
/// Weights w_i = R_i² (area), angles about O; A_k = |Σ w e^{ikθ}| / Σ w.
AngularModes surfaceLargeGrainModes(const GrainModel& model, const GrainState& state);

}  // namespace rubble::sim

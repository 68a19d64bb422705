#pragma once
// The O(n) sweeps of a soft step (verlet.h) over a range of grains, compiled for each instruction
// set (isa.h) and picked at run time: the same element-wise operations, so the same bits. The
// structs carry the arrays already offset to the range's first grain.

#include <cstddef>

#include "sim/backend.h"
#include "sim/backends/soft/isa.h"
#include "sim/grains.h"
#include "sim/neighbor_list.h"

namespace rubble::sim::soft {

/// The arrays of kickDriftField (opening kick, drift, field force).
struct Sweep {
  std::size_t n;
  double dt, c;
  const double *lim2, *im, *ij, *mass, *xb, *yb, *rad;
  double *vx, *vy, *w, *x, *y, *th, *ux, *uy, *uw, *uwr, *fx, *fy, *tq, *vpx, *vpy;
};
/// The arrays of closingKick.
struct Kick {
  std::size_t n;
  double h;
  const double *im, *ij, *fx, *fy, *tq, *ux, *uy, *uw;
  double *vx, *vy, *w;
};
/// The arrays of closingKickLook.
struct Look {
  std::size_t n;
  double dt;
  const double *im, *ij, *fx, *fy, *tq, *x, *y, *xb, *yb, *lim2, *ux, *uy, *uw;
  double *vx, *vy, *w;
};

/// The opening sweep's arrays for grains [begin, end): the state's, the list's build positions
/// and limits, and the backend's ux, uy, uw (null in place: one part), ω R and predicted
/// velocities (full arrays, offset here).
Sweep sweepArrays(const NeighborList& list, std::size_t begin, std::size_t end,
                  const StepInput& in, const GrainModel& model, GrainState& s, double* ux,
                  double* uy, double* uw, double* uwr, double* vpx, double* vpy);
/// The look-ahead closing kick's arrays for grains [begin, end), step dt [s]; ux, uy, uw the
/// backend's half-step velocities (full arrays, offset here; null in place).
Look lookArrays(const NeighborList& list, std::size_t begin, std::size_t end, double dt,
                const GrainModel& model, GrainState& s, const double* ux, const double* uy,
                const double* uw);

/// kickDriftField; returns its stale flag.
int openSweepFor(Isa isa, bool inPlace, const Sweep& a);
/// closingKick.
void closeSweepFor(Isa isa, bool inPlace, const Kick& a);
/// closingKickLook; returns its look-ahead stale flag.
int closeLookFor(Isa isa, bool inPlace, const Look& a);

}  // namespace rubble::sim::soft

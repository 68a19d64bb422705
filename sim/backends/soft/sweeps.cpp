// The sweeps of sweeps.h: each compiled for SSE2, AVX2 and AVX-512 (isa.h) from the same
// element-wise loops of verlet.h.

#include "sim/backends/soft/sweeps.h"

#include "sim/backends/soft/verlet.h"

namespace rubble::sim::soft {

namespace {
// The sweeps' bodies, inlined into each instruction-set variant below.
template <bool kInPlace>
[[gnu::always_inline]] inline int openSweep(const Sweep& a) {
  return kickDriftField<kInPlace>(a.n, a.dt, a.c, a.lim2, a.im, a.ij, a.mass, a.xb, a.yb, a.rad,
                                  a.vx, a.vy, a.w, a.x, a.y, a.th, a.ux, a.uy, a.uw, a.uwr, a.fx,
                                  a.fy, a.tq, a.vpx, a.vpy);
}
template <bool kInPlace>
[[gnu::always_inline]] inline int closeSweep(const Kick& a) {
  closingKick<kInPlace>(a.n, a.h, a.im, a.ij, a.fx, a.fy, a.tq, a.ux, a.uy, a.uw, a.vx, a.vy,
                        a.w);
  return 0;
}
template <bool kInPlace>
[[gnu::always_inline]] inline int closeLook(const Look& a) {
  return closingKickLook<kInPlace>(a.n, a.dt, a.im, a.ij, a.fx, a.fy, a.tq, a.x, a.y, a.xb, a.yb,
                                   a.lim2, a.ux, a.uy, a.uw, a.vx, a.vy, a.w);
}
// One body compiled for each instruction set, and the pick at run time.
template <class A, int (*kBody)(const A&)>
int sse2(const A& a) {
  return kBody(a);
}
template <class A, int (*kBody)(const A&)>
[[gnu::target("avx2")]] int avx2(const A& a) {
  return kBody(a);
}
template <class A, int (*kBody)(const A&)>
[[gnu::target("avx512f")]] int avx512(const A& a) {
  return kBody(a);
}
template <class A, int (*kBody)(const A&)>
int onIsa(Isa isa, const A& a) {
  return isa == Isa::kAvx512 ? avx512<A, kBody>(a)
         : isa == Isa::kAvx2 ? avx2<A, kBody>(a)
                             : sse2<A, kBody>(a);
}
}  // namespace

Look lookArrays(const NeighborList& list, std::size_t begin, std::size_t end, double dt,
                const GrainModel& model, GrainState& s, const double* ux, const double* uy,
                const double* uw) {
  return {end - begin,
          dt,
          model.invMass.data() + begin,
          model.invInertia.data() + begin,
          s.fx.data() + begin,
          s.fy.data() + begin,
          s.torque.data() + begin,
          s.x.data() + begin,
          s.y.data() + begin,
          list.xBuild() + begin,
          list.yBuild() + begin,
          list.staleLimit2() + begin,
          ux ? ux + begin : nullptr,
          uy ? uy + begin : nullptr,
          uw ? uw + begin : nullptr,
          s.vx.data() + begin,
          s.vy.data() + begin,
          s.omega.data() + begin};
}

Sweep sweepArrays(const NeighborList& list, std::size_t begin, std::size_t end,
                  const StepInput& in, const GrainModel& model, GrainState& s, double* ux,
                  double* uy, double* uw, double* uwr, double* vpx, double* vpy) {
  return {end - begin,
          in.dt,
          in.fieldEnd,
          list.staleLimit2() + begin,
          model.invMass.data() + begin,
          model.invInertia.data() + begin,
          model.mass.data() + begin,
          list.xBuild() + begin,
          list.yBuild() + begin,
          model.radius.data() + begin,
          s.vx.data() + begin,
          s.vy.data() + begin,
          s.omega.data() + begin,
          s.x.data() + begin,
          s.y.data() + begin,
          s.angle.data() + begin,
          ux,
          uy,
          uw,
          uwr + begin,
          s.fx.data() + begin,
          s.fy.data() + begin,
          s.torque.data() + begin,
          vpx + begin,
          vpy + begin};
}

int closeLookFor(Isa isa, bool inPlace, const Look& a) {
  return inPlace ? onIsa<Look, closeLook<true>>(isa, a) : onIsa<Look, closeLook<false>>(isa, a);
}

int openSweepFor(Isa isa, bool inPlace, const Sweep& a) {
  return inPlace ? onIsa<Sweep, openSweep<true>>(isa, a) : onIsa<Sweep, openSweep<false>>(isa, a);
}

void closeSweepFor(Isa isa, bool inPlace, const Kick& a) {
  if (inPlace)
    onIsa<Kick, closeSweep<true>>(isa, a);
  else
    onIsa<Kick, closeSweep<false>>(isa, a);
}

}  // namespace rubble::sim::soft

// Does the order of the grains' numbers matter to the soft solver's speed? The same pile stepped
// in the scene's order, renumbered along a Hilbert curve over 1 m cells (what a space-filling-
// curve renumbering at each list build would give at best, without its own cost), and in a random
// order, alternately in blocks of steps, in one run:
//   build/bench/grain_order            # the reference pile at rest (t = 20 s on) and 1e5 grains
// The renumbered piles are built by World::fromState from the permuted grains and contact history
// (a pair's ξ does not change when its grains swap roles), so each steps the same physics in
// another summation order (its trajectory drifts apart chaotically, its cost does not).
// Also `grain_order --lists`: neighbour-list builds per 1000 steps and listed pairs, in the
// collapse (steps 1000-9000), at rest (t = 20-24 s) and through quake 2 (t = 24-45 s).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numeric>

#include "scenes/piles.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/world.h"

namespace {

using rubble::sim::World;

// Position along a Hilbert curve of order `order` over the cell (x, y).
std::uint64_t hilbert(std::uint32_t x, std::uint32_t y, int order) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << (order - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

template <class V>
V permuted(const V& v, const std::vector<std::uint32_t>& order) {
  V out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  return out;
}

// Grain k of the new world is grain order[k] of w.
std::unique_ptr<World> renumbered(const World& w, const std::vector<std::uint32_t>& order) {
  const rubble::sim::GrainModel& m = w.model();
  rubble::sim::GrainModel m2;
  m2.radius = permuted(m.radius, order);
  m2.mass = permuted(m.mass, order);
  m2.invMass = permuted(m.invMass, order);
  m2.inertia = permuted(m.inertia, order);
  m2.invInertia = permuted(m.invInertia, order);
  m2.large = permuted(m.large, order);
  rubble::sim::WorldState s = w.save();
  rubble::sim::GrainState& g = s.grains;
  const rubble::sim::GrainState g0 = g;
  for (auto [to, from] : {std::pair{&g.x, &g0.x}, {&g.y, &g0.y}, {&g.vx, &g0.vx}, {&g.vy, &g0.vy},
                          {&g.angle, &g0.angle}, {&g.omega, &g0.omega}, {&g.fx, &g0.fx},
                          {&g.fy, &g0.fy}, {&g.torque, &g0.torque}})
    *to = permuted(*from, order);
  std::vector<std::uint32_t> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<std::uint32_t>(k);
  for (auto& c : s.contacts) {
    const std::uint32_t i = rank[c.i], j = rank[c.j];
    c.i = std::min(i, j);
    c.j = std::max(i, j);
  }
  std::sort(s.contacts.begin(), s.contacts.end(),
            [](const auto& p, const auto& q) { return p.i < q.i || (p.i == q.i && p.j < q.j); });
  auto made = World::fromState(w.scene(), std::move(m2), s);
  if (!made) {
    std::fprintf(stderr, "%s\n", made.error().message.c_str());
    std::exit(1);
  }
  return std::move(*made);
}

std::vector<std::uint32_t> hilbertOrder(const World& w) {
  const auto& s = w.state();
  const double x0 = *std::min_element(s.x.begin(), s.x.end());
  const double y0 = *std::min_element(s.y.begin(), s.y.end());
  std::vector<std::uint64_t> key(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    key[i] = hilbert(static_cast<std::uint32_t>(s.x[i] - x0), static_cast<std::uint32_t>(s.y[i] - y0),
                     16);
  std::vector<std::uint32_t> order(s.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](auto p, auto q) { return key[p] < key[q]; });
  return order;
}

std::vector<std::uint32_t> randomOrder(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::uint64_t r = 88172645463325252ull;  // xorshift64: a fixed shuffle
  for (std::size_t k = n - 1; k > 0; --k) {
    r ^= r << 13;
    r ^= r >> 7;
    r ^= r << 17;
    std::swap(order[k], order[r % (k + 1)]);
  }
  return order;
}

// µs per step of each world, stepped alternately `rounds` times `steps` steps.
void compare(const char* what, std::vector<World*> worlds, int rounds, int steps) {
  std::vector<double> seconds(worlds.size(), 0.0);
  for (int r = 0; r < rounds; ++r)
    for (std::size_t k = 0; k < worlds.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int s = 0; s < steps; ++s) worlds[k]->step();
      seconds[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  const double per = 1e6 / (static_cast<double>(rounds) * steps);
  std::printf("%s: scene order %.2f us/step, Hilbert %.2f (%.2fx), random %.2f (%.2fx)\n", what,
              seconds[0] * per, seconds[1] * per, seconds[0] / seconds[1], seconds[2] * per,
              seconds[0] / seconds[2]);
}

void lists() {
  auto pile = rubble::scenes::referencePile();
  World& w = **pile;
  auto& soft = dynamic_cast<rubble::sim::soft::SoftBackend&>(w.backend());
  auto stretch = [&](const char* what, auto until) {
    const std::int64_t b0 = soft.listBuilds(), k0 = w.stepsTaken();
    double pairs = 0.0;
    while (!until()) {
      w.step();
      pairs += static_cast<double>(soft.listedPairs());
    }
    const double steps = static_cast<double>(w.stepsTaken() - k0);
    std::printf("%s: %.2f builds per 1000 steps, %.0f listed pairs, %lld contacts\n", what,
                1000.0 * static_cast<double>(soft.listBuilds() - b0) / steps, pairs / steps,
                static_cast<long long>(w.backend().totals().contacts));
  };
  while (w.stepsTaken() < 1000) w.step();
  stretch("collapse (steps 1000-9000)", [&] { return w.stepsTaken() >= 9000; });
  while (w.time() < 20.0) w.step();
  stretch("at rest (t = 20-24 s)", [&] { return w.time() >= 24.0; });
  stretch("quake 2 (t = 24-45 s)", [&] { return w.time() >= 45.0; });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && !std::strcmp(argv[1], "--lists")) {
    lists();
    return 0;
  }
  {
    auto pile = rubble::scenes::referencePile();
    World& w = **pile;
    while (w.time() < 20.0) w.step();
    auto h = renumbered(w, hilbertOrder(w));
    auto r = renumbered(w, randomOrder(w.model().size()));
    compare("reference pile at rest (t = 20-24 s)", {&w, h.get(), r.get()}, 8, 1000);
  }
  {
    auto rings = rubble::scenes::squeezedRings(100000);
    World& w = **rings;
    w.step();
    auto h = renumbered(w, hilbertOrder(w));
    auto r = renumbered(w, randomOrder(w.model().size()));
    compare("100 000 grains, squeezed rings", {&w, h.get(), r.get()}, 4, 10);
  }
  return 0;
}

// Speed against error (docs/SPEED_VS_ERROR.md): for each configuration, its cost and four errors
// against a reference (the soft backend at dt = 5e-5 s), measured side by side in one run, written
// to docs/SPEED_VS_ERROR.md with a Pareto plot docs/img/speed_vs_error.png.
//
// Run: build/bench/speed_vs_error [--quick] [--docs DIR] [--threads N] [--cost-only Q]
//   --quick: 6 quakes instead of 50 and 2 seeds (a smoke test of the pipeline, not a result).
//   --cost-only Q: the cost columns alone, from one seed and Q quakes per configuration (runs
//   `threads` at a time as the full run does), printed as a table; no errors, nothing written.
//
// Errors: (a) restitution of two R = 0.4 grains against the exact solution; (b) position RMS
// after one full quake from the same settled state, in units of the mean small radius (0.5 m);
// (c) |Ψ - Ψ_ref| after Q quakes, mean over seeds, beside the seed-to-seed spread of Ψ_ref;
// (d) energy injected by one quake into the settled pile against Σ m (g/R) r² sinh²(T_S√(g/R)).
// Cost: wall seconds per quake and µs per simulated second, from the (c) runs.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/plot/plot.h"
#include "scenes/piles.h"
#include "scenes/two_grains.h"
#include "sim/backend.h"
#include "sim/contact_restitution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scene_io.h"
#include "sim/observables.h"
#include "sim/world.h"

namespace {

using namespace rubble::sim;

struct Config {
  std::string name;
  std::string note;
  std::vector<std::string> sets;  // scene overrides
};

struct ConfigResult {
  double restitutionError = NAN;  // (a) relative
  double positionRms = NAN;       // (b) / 0.5 m, after the whole period
  double quakeRms = NAN;          // (b') / 0.5 m, at the end of the quake (t = T + T_S)
  double psiError = NAN;          // (c) mean |Ψ - Ψ_ref|
  double psiMean = NAN;           // mean Ψ over seeds at the end
  double energyError = NAN;       // (d) relative
  double wallPerQuake = NAN;      // s
  double usPerSimSecond = NAN;    // µs of wall per simulated second
  std::vector<double> psiBySeed;
  bool failed = false;
  std::string failure;
};

SceneDef configured(const SceneDef& base, const Config& c) {
  SceneDef s = base;
  s.allowUnstableDt = true;
  for (const std::string& set : c.sets) {
    Status st = applyOverride(s, set);
    if (!st) {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), st.error().message.c_str());
      std::exit(2);
    }
  }
  return s;
}

double wallSeconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// (a) Mean relative error of e for two R = 0.4 grains over 8 phases of the contact start.
double restitutionError(const SceneDef& s) {
  const double exact = linearContact(s.contact.kn, s.contact.gamma, effectiveMass(0.16, 0.16),
                                     s.contact.attractiveDashpot)
                           .restitution;
  const double dtUsed = findBackend(s.backend)->timeStep(s);
  double sum = 0.0;
  const int phases = 8;
  for (int p = 0; p < phases; ++p) {
    rubble::scenes::HeadOn h;
    h.ri = h.rj = 0.4;
    h.shift = 0.5 * dtUsed * p / phases;
    h.inertiaScale = INFINITY;
    const rubble::scenes::Rebound r = rubble::scenes::measureRestitution(s, h);
    if (!r.failure.empty()) return NAN;
    sum += std::abs(r.restitution / exact - 1.0);
  }
  return sum / phases;
}

// The settled state of seed 1 after the collapse period, at the reference dt.
struct Settled {
  GrainModel model;
  GrainState state;
  std::vector<ContactHistoryEntry> contacts;  // soft contact history: restarts keep the springs
};

Settled settle(const SceneDef& ref) {
  auto settled = rubble::scenes::settledPile(ref);
  if (!settled) {
    std::fprintf(stderr, "settling the reference pile: %s\n", settled.error().message.c_str());
    std::exit(1);
  }
  const World& w = **settled;
  return {w.model(), w.state(), w.save().contacts};
}

// Runs one full period starting at quake 1 from the settled state; returns positions, and the
// energy gained by the end of the quake (in the normal field) for (d).
struct QuakeOutcome {
  GrainState afterQuake;  // at t = T + T_S
  GrainState end;         // at the period end
  double injected = NAN;
  double predicted = NAN;
  bool failed = false;
};

QuakeOutcome oneQuake(const SceneDef& s, const Settled& st) {
  QuakeOutcome q;
  auto created = World::create(s, st.model, st.state);
  if (!created) {
    q.failed = true;
    return q;
  }
  World& w = **created;
  w.setClock(1, 0, 0);
  w.stateChanged();           // forces in the field of t = T
  if (s.backend == "soft") {  // the settled springs back, forces as just computed
    WorldState springs = w.save();
    springs.contacts = st.contacts;
    (void)w.restore(springs);
  }
  const double g = s.field.g, om = std::sqrt(g / w.rAst());
  double sumMr2 = 0.0;
  for (std::size_t i = 0; i < st.model.size(); ++i)
    sumMr2 += st.model.mass[i] * (st.state.x[i] * st.state.x[i] + st.state.y[i] * st.state.y[i]);
  q.predicted = sumMr2 * om * om * std::pow(std::sinh(s.quake.duration * om), 2);
  const double before = w.energies().total();
  while (w.time() < s.quake.period + s.quake.duration - 1e-9) {
    if (w.step() == StepOutcome::Failed) {
      q.failed = true;
      return q;
    }
  }
  const Energies e = w.energies();
  double fieldNormal = 0.0;
  for (std::size_t i = 0; i < w.model().size(); ++i)
    fieldNormal += 0.5 * om * om * w.model().mass[i] *
                   (w.state().x[i] * w.state().x[i] + w.state().y[i] * w.state().y[i]);
  q.injected = e.kinetic() + e.contact + fieldNormal - before;
  q.afterQuake = w.state();
  for (;;) {
    const StepOutcome r = w.step();
    if (r == StepOutcome::Failed) {
      q.failed = true;
      return q;
    }
    if (r == StepOutcome::PeriodEnd) break;
  }
  q.end = w.state();
  return q;
}

// (c) Ψ after `quakes` quakes for one seed, with the wall time.
struct PsiRun {
  int skipped = 0;  // periods that rest detection ended early
  double psi = NAN;
  double wall = 0.0;
  double simSeconds = 0.0;
  bool failed = false;
  std::string failure;
};

PsiRun psiAfter(SceneDef s, std::uint64_t seed, int quakes) {
  s.init.seed = seed;
  PsiRun r;
  auto created = World::create(s);
  if (!created) {
    r.failed = true;
    r.failure = created.error().message;
    return r;
  }
  World& w = **created;
  r.wall = wallSeconds([&] {
    for (;;) {
      const StepOutcome o = w.step();
      if (o == StepOutcome::Failed) {
        r.failed = true;
        r.failure = w.failure();
        return;
      }
      if (o == StepOutcome::PeriodEnd) {
        r.skipped += w.skippedRest() ? 1 : 0;
        if (w.period() >= quakes) return;
      }
    }
  });
  r.psi = normalizedPsi(w.model(), w.state());
  r.simSeconds = w.time();
  return r;
}

double rms(const GrainState& a, const GrainState& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    s += (a.x[i] - b.x[i]) * (a.x[i] - b.x[i]) + (a.y[i] - b.y[i]) * (a.y[i] - b.y[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

std::string fmt(double v, const char* f = "%.3g") {
  if (std::isnan(v)) return "—";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Runs task(k) for k = 0 ... n-1 on `threads` threads, started in that order (the callers sort
// the longest first); done(k, result) runs under one lock, so results and output never interleave.
template <class Task, class Done>
void runQueue(std::size_t n, unsigned threads, Task task, Done done) {
  std::mutex mu;
  std::size_t next = 0;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (;;) {
        std::size_t k;
        {
          std::lock_guard<std::mutex> lock(mu);
          if (next == n) return;
          k = next++;
        }
        auto r = task(k);
        std::lock_guard<std::mutex> lock(mu);
        done(k, r);
      }
    });
  for (auto& t : pool) t.join();
}

// The cost columns alone (--cost-only): each configuration (and the reference) runs `quakes`
// quakes of seed 1, `threads` runs at a time, longest first; wall s per period (the collapse
// period counted as one, as in the full table) and µs of wall per simulated second.
int costTable(const SceneDef& base, const std::vector<Config>& configs, const Config& refConfig,
              int quakes, unsigned threads) {
  std::vector<Config> all = configs;
  all.push_back(refConfig);
  std::vector<PsiRun> runs(all.size());
  std::vector<std::size_t> order(all.size());
  std::vector<double> stepOf(all.size());
  for (std::size_t c = 0; c < all.size(); ++c) {
    order[c] = c;
    const SceneDef s = configured(base, all[c]);
    stepOf[c] = findBackend(s.backend)->timeStep(s);
  }
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return stepOf[a] < stepOf[b]; });
  runQueue(
      order.size(), threads,
      [&](std::size_t k) { return psiAfter(configured(base, all[order[k]]), 1, quakes); },
      [&](std::size_t k, const PsiRun& r) { runs[order[k]] = r; });
  const double paper = runs[2].wall / (quakes + 1);
  std::printf("| configuration | cost: wall s / quake | speed-up vs paper dt | µs / simulated s |\n"
              "|---|---|---|---|\n");
  for (std::size_t c = 0; c < all.size(); ++c) {
    const PsiRun& r = runs[c];
    const double perQuake = r.wall / (quakes + 1);
    std::printf("| %s | %s | %s× | %s |%s\n", all[c].name.c_str(), fmt(perQuake).c_str(),
                fmt(paper / perQuake, "%.2f").c_str(), fmt(1e6 * r.wall / r.simSeconds, "%.0f").c_str(),
                r.failed ? (" FAILED: " + r.failure).c_str() : "");
  }
  std::printf("(%d quakes + the collapse period per configuration, seed 1, %u runs at a time)\n",
              quakes, threads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int costOnly = 0;  // quakes per configuration of a cost-only run (0: the full run)
  std::string docs = RUBBLE_SOURCE_DIR "/docs";
  unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--docs") && i + 1 < argc)
      docs = argv[++i];
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--cost-only") && i + 1 < argc && std::atoi(argv[i + 1]) > 0)
      costOnly = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: speed_vs_error [--quick] [--docs DIR] [--threads N] [--cost-only Q]\n");
      return 2;
    }
  }
  const int quakes = quick ? 6 : 50;
  const std::vector<std::uint64_t> seeds =
      quick ? std::vector<std::uint64_t>{1, 2} : std::vector<std::uint64_t>{1, 2, 3};
  auto base = loadScene(RUBBLE_SOURCE_DIR "/assets/scenes/reference.toml");
  if (!base) {
    std::fprintf(stderr, "%s\n", base.error().message.c_str());
    return 2;
  }
  std::vector<Config> configs = {
      {"soft dt=2e-3", "4x the paper's step", {"dt=2e-3"}},
      {"soft dt=1e-3", "", {"dt=1e-3"}},
      {"soft dt=5e-4", "the paper's step", {"dt=5e-4"}},
      {"soft dt=2.5e-4", "", {"dt=2.5e-4"}},
      {"soft dt=1e-4", "", {"dt=1e-4"}},
      {"soft dt=5e-4 rest-skip", "rest detection on", {"dt=5e-4", "rest.detect=true"}},
      {"soft dt=5e-4 no-sliding",
       "sliding bookkeeping off",
       {"dt=5e-4", "soft.track_sliding=false"}},
      {"soft dt=1e-3 rest-skip", "", {"dt=1e-3", "rest.detect=true"}},
  };
  if (const BackendInfo* b2 = findBackend("box2d"); b2 && b2->create) {
    configs.push_back(
        {"box2d dt=1/60 8/3", "", {"backend=box2d", "box2d.dt=0.016666666666666666"}});
    configs.push_back({"box2d dt=1/120 8/3", "default", {"backend=box2d"}});
    configs.push_back(
        {"box2d dt=1/240 8/3", "", {"backend=box2d", "box2d.dt=0.004166666666666667"}});
    configs.push_back(
        {"box2d dt=1/120 20/8",
         "more iterations",
         {"backend=box2d", "box2d.velocity_iterations=20", "box2d.position_iterations=8"}});
  }
  const Config refConfig{"reference soft dt=5e-5", "", {"dt=5e-5"}};
  const SceneDef ref = configured(*base, refConfig);
  if (costOnly > 0) return costTable(*base, configs, refConfig, costOnly, threads);

  std::printf("settling the reference pile (dt = 5e-5 s)...\n");
  const Settled settled = settle(ref);
  const QuakeOutcome refQuake = oneQuake(ref, settled);

  // Every (configuration or reference) × seed run of (c) is one task; tasks run on `threads`.
  std::vector<Config> all = configs;
  all.push_back(refConfig);
  std::vector<std::vector<PsiRun>> psi(all.size(), std::vector<PsiRun>(seeds.size()));
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t c = 0; c < all.size(); ++c)
    for (std::size_t s = 0; s < seeds.size(); ++s) tasks.emplace_back(c, s);
  std::vector<double> stepOf(all.size());  // the step each configuration runs at
  for (std::size_t c = 0; c < all.size(); ++c) {
    const SceneDef s = configured(*base, all[c]);
    stepOf[c] = findBackend(s.backend)->timeStep(s);
  }
  std::sort(tasks.begin(), tasks.end(),  // longest (smallest step) first
            [&](auto a, auto b) { return stepOf[a.first] < stepOf[b.first]; });
  runQueue(
      tasks.size(), threads,
      [&](std::size_t k) {
        const auto [c, s] = tasks[k];
        return psiAfter(configured(*base, all[c]), seeds[s], quakes);
      },
      [&](std::size_t k, const PsiRun& r) {
        const auto [c, s] = tasks[k];
        psi[c][s] = r;
        std::printf("  %-26s seed %llu: Psi(%d) = %.4f, %.1f s wall%s\n", all[c].name.c_str(),
                    static_cast<unsigned long long>(seeds[s]), quakes, r.psi, r.wall,
                    r.failed ? (" FAILED: " + r.failure).c_str() : "");
        std::fflush(stdout);
      });

  const std::vector<PsiRun>& refPsi = psi.back();
  double refMean = 0.0, refSpread = 0.0;
  for (const PsiRun& r : refPsi) refMean += r.psi / static_cast<double>(seeds.size());
  for (const PsiRun& r : refPsi) refSpread += std::pow(r.psi - refMean, 2);
  refSpread = std::sqrt(refSpread / static_cast<double>(seeds.size() - 1));

  std::vector<ConfigResult> results(configs.size());
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const SceneDef s = configured(*base, configs[c]);
    ConfigResult& r = results[c];
    r.restitutionError = restitutionError(s);
    const QuakeOutcome q = oneQuake(s, settled);
    if (!q.failed) {
      r.positionRms = rms(q.end, refQuake.end) / 0.5;
      r.quakeRms = rms(q.afterQuake, refQuake.afterQuake) / 0.5;
      r.energyError = q.injected / q.predicted - 1.0;
    }
    double wall = 0.0, sim = 0.0, err = 0.0, mean = 0.0;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const PsiRun& p = psi[c][k];
      if (p.failed) {
        r.failed = true;
        r.failure = p.failure;
      }
      wall += p.wall;
      sim += p.simSeconds;
      err += std::abs(p.psi - refPsi[k].psi) / static_cast<double>(seeds.size());
      mean += p.psi / static_cast<double>(seeds.size());
      r.psiBySeed.push_back(p.psi);
    }
    r.psiError = err;
    r.psiMean = mean;
    r.wallPerQuake = wall / static_cast<double>(seeds.size() * (quakes + 1));
    r.usPerSimSecond = 1e6 * wall / sim;
    std::printf("%-26s (a) %.4f (b) %.4f (c) %.4f (d) %+.4f  %.3f s/quake\n",
                configs[c].name.c_str(), r.restitutionError, r.positionRms, r.psiError,
                r.energyError, r.wallPerQuake);
  }
  // The "only what it needs" switches on a scene where the pile does come to rest (J* = 1):
  // each switch against the same scene without it, Ψ after the same quakes and seeds.
  auto rot = loadScene(RUBBLE_SOURCE_DIR "/assets/scenes/realistic_rotation.toml");
  if (!rot) {
    std::fprintf(stderr, "%s\n", rot.error().message.c_str());
    return 2;
  }
  const std::vector<Config> switches = {
      {"J*=1: dt=5e-4", "baseline", {}},
      {"J*=1: dt=5e-4 rest-skip", "rest detection on", {"rest.detect=true"}},
      {"J*=1: dt=5e-4 no-sliding", "sliding bookkeeping off", {"soft.track_sliding=false"}},
      {"J*=1: dt=5e-4 rest-skip no-sliding",
       "both",
       {"rest.detect=true", "soft.track_sliding=false"}},
  };
  std::vector<std::vector<PsiRun>> switchPsi(switches.size(), std::vector<PsiRun>(seeds.size()));
  runQueue(
      switches.size() * seeds.size(), threads,
      [&](std::size_t k) {
        return psiAfter(configured(*rot, switches[k / seeds.size()]), seeds[k % seeds.size()],
                        quakes);
      },
      [&](std::size_t k, const PsiRun& r) {
        const std::size_t c = k / seeds.size(), sd = k % seeds.size();
        switchPsi[c][sd] = r;
        std::printf("  %-34s seed %llu: Psi(%d) = %.4f, %.1f s wall\n", switches[c].name.c_str(),
                    static_cast<unsigned long long>(seeds[sd]), quakes, r.psi, r.wall);
        std::fflush(stdout);
      });

  double refWall = 0.0;
  for (const PsiRun& p : refPsi) refWall += p.wall;
  refWall /= static_cast<double>(seeds.size() * (quakes + 1));
  const double paperWall = results[2].wallPerQuake;

  std::string md;
  md += "# Speed against error\n\n";
  md += quick ? "**Quick mode (smoke test): not a result.**\n\n" : "";
  md +=
      "Generated by `build/bench/speed_vs_error` (bench/speed_vs_error.cpp) on a 2-core AMD EPYC "
      "VM (Debian 12, g++ 12 -O2, x86-64 baseline ISA), " +
      std::to_string(threads) +
      " runs at a time. Scene: assets/scenes/reference.toml (1000 grains, μ = 0.8, T_S = 1.25 s, "
      "J* = 1e4). Reference: the soft backend at dt = 5e-5 s. " +
      std::to_string(quakes) + " quakes × " + std::to_string(seeds.size()) +
      " seeds per configuration.\n\n";
  md +=
      "| configuration | note | cost: wall s / quake | speed-up vs paper dt | µs / simulated s | "
      "(a) e error, R=0.4 pair | (b') position RMS at the quake's end [R_small] | (b) position RMS "
      "after the full quake period [R_small] | (c) mean abs(ΔΨ) after " +
      std::to_string(quakes) +
      " quakes | (d) quake energy vs formula |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const ConfigResult& r = results[c];
    md += "| " + configs[c].name + " | " + configs[c].note +
          (r.failed ? " (FAILED: " + r.failure + ")" : "") + " | " + fmt(r.wallPerQuake) + " | " +
          fmt(paperWall / r.wallPerQuake, "%.2f") + "× | " + fmt(r.usPerSimSecond, "%.0f") + " | " +
          fmt(100 * r.restitutionError, "%.2f %%") + " | " + fmt(r.quakeRms) + " | " +
          fmt(r.positionRms) + " | " + fmt(r.psiError, "%.4f") + " | " +
          fmt(100 * r.energyError, "%+.2f %%") + " |\n";
  }
  md += "| reference soft dt=5e-5 | | " + fmt(refWall) + " | " + fmt(paperWall / refWall, "%.2f") +
        "× | | | | | 0 | " + fmt(100 * (refQuake.injected / refQuake.predicted - 1.0), "%+.2f %%") +
        " |\n\n";
  md += "Seed-to-seed spread of the reference Ψ after " + std::to_string(quakes) +
        " quakes (standard deviation over " + std::to_string(seeds.size()) + " seeds): **" +
        fmt(refSpread, "%.4f") + "** (mean Ψ " + fmt(refMean, "%.4f") +
        "). A configuration whose (c) is below this spread is, for the segregation statistics, as "
        "good as the "
        "reference: chaos makes single trajectories diverge within a quake (see (b)), so (c) is "
        "the error that "
        "matters.\n";

  {
    double base = 0.0, baseMean = 0.0, baseSpread = 0.0;
    for (const PsiRun& p : switchPsi[0]) {
      base += p.wall;
      baseMean += p.psi / static_cast<double>(seeds.size());
    }
    for (const PsiRun& p : switchPsi[0]) baseSpread += std::pow(p.psi - baseMean, 2);
    baseSpread = std::sqrt(baseSpread / static_cast<double>(seeds.size() - 1));
    md +=
        "\n## The \"only what it needs\" switches (assets/scenes/realistic_rotation.toml, J* = "
        "1)\n\n"
        "Each switch against the same scene without it, same seeds and quakes. The reference scene "
        "(J* = 1e4) never comes to rest before the period ends (grains with a huge moment of "
        "inertia "
        "keep rolling: the largest speed at a period end is 0.05-0.5 m/s), so rest detection "
        "cannot act "
        "there; at J* = 1 it can.\n\n| configuration | wall s / quake | speed-up | mean abs(ΔΨ) vs "
        "baseline | "
        "quakes ended early |\n|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < switches.size(); ++c) {
      double wall = 0.0, err = 0.0;
      for (std::size_t k = 0; k < seeds.size(); ++k) {
        wall += switchPsi[c][k].wall;
        err +=
            std::abs(switchPsi[c][k].psi - switchPsi[0][k].psi) / static_cast<double>(seeds.size());
      }
      md += "| " + switches[c].name + " | " +
            fmt(wall / static_cast<double>(seeds.size() * (quakes + 1))) + " | " +
            fmt(base / wall, "%.2f") + "× | " + fmt(err, "%.4f") + " | " +
            std::to_string(switchPsi[c][0].skipped) + " of " + std::to_string(quakes + 1) +
            " (seed 1) |\n";
    }
    md += "\nSeed-to-seed spread of the baseline Ψ: " + fmt(baseSpread, "%.4f") + ".\n";
  }

  // The Pareto plot: cost against (c), and against (b').
  using namespace rubble::render::plot;
  Figure fig;
  fig.height = 1000;
  Panel a;
  a.title = "cost against statistical error (c)";
  a.xLabel = "wall seconds per quake";
  a.yLabel = "mean |ΔΨ| after " + std::to_string(quakes) + " quakes";
  a.xLog = true;
  a.yLog = true;
  Panel b = a;
  b.title = "cost against trajectory error (b')";
  b.yLabel = "position RMS at the quake's end [R_small]";
  Series sa, sb;
  sa.line = sb.line = false;
  sa.marker = sb.marker = Marker::Circle;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const ConfigResult& r = results[c];
    if (r.psiError > 0 && r.wallPerQuake > 0) {
      sa.x.push_back(r.wallPerQuake);
      sa.y.push_back(r.psiError);
      sa.pointLabels.push_back(configs[c].name);
    }
    if (r.quakeRms > 0 && r.wallPerQuake > 0) {
      sb.x.push_back(r.wallPerQuake);
      sb.y.push_back(r.quakeRms);
      sb.pointLabels.push_back(configs[c].name);
    }
  }
  a.series = {sa};
  if (refSpread > 0) a.references.push_back({refSpread, "seed-to-seed spread of Ψ_ref", 1});
  b.series = {sb};
  fig.panels = {a, b};
  gridLayout(fig, 2, 1);
  const std::string png = docs + "/img/speed_vs_error" + (quick ? "_quick" : "") + ".png";
  if (Status st = savePlot(fig, png); !st) std::fprintf(stderr, "%s\n", st.error().message.c_str());
  md += "\n![speed against error](img/speed_vs_error" + std::string(quick ? "_quick" : "") +
        ".png)\n";
  const std::string mdPath =
      docs + (quick ? "/SPEED_VS_ERROR_quick.md" : "/SPEED_VS_ERROR_table.md");
  if (Status st = writeFileAtomic(mdPath, md); !st) {
    std::fprintf(stderr, "%s\n", st.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s and %s\n", mdPath.c_str(), png.c_str());
  return 0;
}

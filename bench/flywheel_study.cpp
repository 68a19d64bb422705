// Study (not a benchmark): where a pile's rotational energy comes from and where it goes, quake by
// quake (docs/FLYWHEELS.md). Every step is booked by the energy ledger
// (sim/analysis/energy_ledger.h); each period is cut into phases:
//   quake     [N T, N T + T_S]             the field reversed
//   collapse  [N T + T_S, t_c]             until the translational energy falls below 1 % of its
//                                          peak since the quake began (period 0: since t = 0)
//   rest      [t_c, (N + 1) T]             the pile otherwise still
// and for each phase it writes one CSV row: rotational energy and spin at both ends, the torques'
// work on rotation, what normal law and sliding dissipated, the mean sliding fraction, how
// one-signed each grain's torque was (torque_coherence = Σ_i |∫τ_i dt| / Σ_i ∫|τ_i| dt), whether
// the torques reinforce the spin a grain already has (corr_spin: correlation over grains of ∫τ_i dt
// with J_i ω_i at the phase's start) and push each grain the same way every quake (corr_previous:
// with ∫τ_i dt of the same phase one quake earlier), and in the rest phase the spin-down time of
// Σ J|ω| against the flywheel estimate Σ J|ω| / Σ μ f_n (R_i + R_j); gearing at the phase's end
// (LedgerSpin::gearing: 0 when touching neighbours turn like meshed gears, 1 when unrelated).
//
// Run: build/bench/flywheel_study SCENE --quakes N [--set key=value ...] [--out FILE.csv]
// (rest detection is switched off: the ledger needs every step).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/analysis/energy_ledger.h"
#include "sim/io/scene_io.h"
#include "sim/world.h"

namespace {

using namespace rubble::sim;

// Least-squares slope of y(t).
double slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  if (t.size() < 3) return std::nan("");
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sy += y[k];
    stt += t[k] * t[k];
    sty += t[k] * y[k];
  }
  const double d = n * stt - st * st;
  return d > 0 ? (n * sty - st * sy) / d : std::nan("");
}

// Pearson correlation of a and b over grains (nan if either is constant).
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  if (a.size() != b.size() || a.size() < 2) return std::nan("");
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : std::nan("");
}

struct Phase {
  std::int64_t quake = 0;
  const char* name = "";
  double t0 = 0.0;
  LedgerEnergy e0;
  LedgerSpin s0;
  LedgerFlows f0;
  double alphaSum = 0.0;
  std::int64_t samples = 0;
  std::vector<double> impulse, impulseAbs;  // per grain: ∫τ dt and ∫|τ| dt over the phase
  std::vector<double> spinStart;            // per grain: J ω when the phase opened
  std::vector<double> ts, absSpin;          // samples for the spin-down fit
  double flywheelSum = 0.0;
  std::int64_t flywheelSamples = 0;
};

void open(Phase& p, std::int64_t quake, const char* name, const World& w, const EnergyLedger& l) {
  p.quake = quake;
  p.name = name;
  p.t0 = w.time();
  p.e0 = l.now();
  p.s0 = l.spin();
  p.f0 = l.flows();
  p.alphaSum = 0.0;
  p.samples = 0;
  p.impulse.assign(w.model().size(), 0.0);
  p.spinStart.assign(w.model().size(), 0.0);
  for (std::size_t i = 0; i < w.model().size(); ++i)
    if (w.model().invInertia[i] > 0) p.spinStart[i] = w.model().inertia[i] * w.state().omega[i];
  p.impulseAbs.assign(w.model().size(), 0.0);
  p.ts.clear();
  p.absSpin.clear();
  p.flywheelSum = 0.0;
  p.flywheelSamples = 0;
}

// previous = the torque impulses of the same phase one quake earlier (empty if none): their
// correlation with this phase's says whether the torques push each grain the same way every quake.
void close(const Phase& p, const World& w, const EnergyLedger& l, FILE* out,
           std::vector<double>& previous) {
  const LedgerEnergy& e = l.now();
  const LedgerSpin& s = l.spin();
  const LedgerFlows& f = l.flows();
  double net = 0.0, abs = 0.0;
  for (std::size_t i = 0; i < p.impulse.size(); ++i) {
    net += std::abs(p.impulse[i]);
    abs += p.impulseAbs[i];
  }
  const double rate = slope(p.ts, p.absSpin);
  double mean = 0.0;
  for (double v : p.absSpin) mean += v;
  mean = p.absSpin.empty() ? std::nan("") : mean / static_cast<double>(p.absSpin.size());
  const double spinDown = rate < 0 ? -mean / rate : std::nan("");
  const double flywheel =
      p.flywheelSamples > 0 ? p.flywheelSum / static_cast<double>(p.flywheelSamples) : std::nan("");
  std::fprintf(out,
               "%lld,%s,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
               "%.6g,%.4f,%.4f,%.4f,%.6g,%.6g,%.3g,%.3g,%.4f,%.4f,%.4f\n",
               static_cast<long long>(p.quake), p.name, p.t0, w.time(), p.e0.rotational,
               e.rotational, f.rotation - p.f0.rotation, e.translational, p.s0.spin, s.spin,
               p.s0.absSpin, s.absSpin, s.orbital, f.normal - p.f0.normal, f.sliding - p.f0.sliding,
               f.parting - p.f0.parting, f.quake - p.f0.quake, e.normalSpring + e.tangentialSpring,
               p.samples ? p.alphaSum / static_cast<double>(p.samples) : std::nan(""),
               s.contacts ? static_cast<double>(s.sliding) / static_cast<double>(s.contacts) : 0.0,
               abs > 0 ? net / abs : std::nan(""), spinDown, flywheel, l.closure(), l.bound(),
               correlation(p.impulse, p.spinStart), correlation(p.impulse, previous), s.gearing());
  std::fflush(out);
  previous = p.impulse;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: flywheel_study SCENE --quakes N [--set key=value ...] [--out FILE]\n");
    return 2;
  }
  auto scene = loadScene(argv[1]);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    return 2;
  }
  std::int64_t quakes = 3;
  std::string outPath;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--quakes" && a + 1 < argc) {
      quakes = std::atoll(argv[++a]);
    } else if (arg == "--set" && a + 1 < argc) {
      if (Status st = applyOverride(*scene, argv[++a]); !st) {
        std::fprintf(stderr, "%s\n", st.error().message.c_str());
        return 2;
      }
    } else if (arg == "--out" && a + 1 < argc) {
      outPath = argv[++a];
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  scene->rest.detect = false;
  auto created = World::create(*scene);
  if (!created) {
    std::fprintf(stderr, "%s\n", created.error().message.c_str());
    return 2;
  }
  World& w = **created;
  FILE* out = outPath.empty() ? stdout : std::fopen(outPath.c_str(), "w");
  if (!out) {
    std::perror(outPath.c_str());
    return 1;
  }
  std::fprintf(out,
               "quake,phase,t0,t1,rot0,rot1,rot_work,trans1,spin0,spin1,abs_spin0,abs_spin1,"
               "orbital1,d_normal,d_sliding,d_parting,w_quake,springs1,alpha_s_mean,alpha_s_end,"
               "torque_coherence,spin_down_time,flywheel_time,closure,bound,corr_spin,"
               "corr_previous,gearing\n");
  const auto wallStart = std::chrono::steady_clock::now();
  EnergyLedger ledger(w);
  const GrainModel& m = w.model();
  const double TS = scene->quake.duration, dt = w.dt();
  Phase p;
  std::vector<double> lastQuake, lastCollapse, lastRest;  // impulses one quake earlier
  auto previous = [&]() -> std::vector<double>& {
    return std::string(p.name) == "quake"  ? lastQuake
           : std::string(p.name) == "rest" ? lastRest
                                           : lastCollapse;
  };
  open(p, 0, "collapse", w, ledger);
  double peak = 0.0, peakTime = 0.0;     // translational energy's peak in this period and when
  double mr2Before = 0.0, mr2Max = 0.0;  // Σ m r² before the quake and at its widest
  auto mr2 = [&] {
    double sum = 0.0;
    for (std::size_t i = 0; i < m.size(); ++i)
      sum += m.mass[i] * (w.state().x[i] * w.state().x[i] + w.state().y[i] * w.state().y[i]);
    return sum;
  };
  const std::int64_t S = w.stepsPerPeriod();
  const auto quakeSteps = static_cast<std::int64_t>(std::lround(TS / dt));
  int stage = 1;  // 0 quake, 1 collapse, 2 rest
  for (;;) {
    const StepOutcome r = w.step();
    if (r == StepOutcome::Failed) {
      std::fprintf(stderr, "%s\n", w.failure().c_str());
      return 1;
    }
    ledger.record(w);
    const GrainState& s = w.state();
    for (std::size_t i = 0; i < m.size(); ++i) {  // rectangle sums of each grain's torque
      p.impulse[i] += s.torque[i] * dt;
      p.impulseAbs[i] += std::abs(s.torque[i]) * dt;
    }
    const LedgerSpin& sp = ledger.spin();
    if (sp.contacts > 0) {
      p.alphaSum += static_cast<double>(sp.sliding) / static_cast<double>(sp.contacts);
      ++p.samples;
    }
    if (ledger.now().translational > peak) {
      peak = ledger.now().translational;
      peakTime = w.time();
    }
    const std::int64_t k = w.stepInPeriod();
    if (stage == 2 && k % 100 == 0) {
      p.ts.push_back(w.time());
      p.absSpin.push_back(sp.absSpin);
      if (std::isfinite(sp.flywheelTime())) {
        p.flywheelSum += sp.flywheelTime();
        ++p.flywheelSamples;
      }
    }
    if (stage != 0 && k % 100 == 0) mr2Max = std::max(mr2Max, mr2());
    // The quake phase runs one step past each edge, so that both halves of each switch of the
    // World's window-averaged field sample (0 at the edge) fall inside it.
    if (stage == 0 && k == quakeSteps + 1) {
      close(p, w, ledger, out, previous());
      open(p, w.period(), "collapse", w, ledger);
      stage = 1;
      mr2Max = mr2();
    } else if (stage == 1 && k % 100 == 0 && ledger.now().translational < 0.01 * peak &&
               w.time() > peakTime &&
               (w.period() == 0 || mr2() < mr2Before + 0.1 * (mr2Max - mr2Before))) {
      close(p, w, ledger, out, previous());  // fallen back and still
      open(p, w.period(), "rest", w, ledger);
      stage = 2;
    }
    if (TS > 0 && k == S - 1) {  // one step before the next quake
      close(p, w, ledger, out, previous());
      if (w.period() + 1 > quakes) break;
      open(p, w.period() + 1, "quake", w, ledger);
      stage = 0;
      peak = 0.0;
      mr2Before = mr2();
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  std::fprintf(stderr, "flywheel_study: %lld quakes, %lld steps, %.1f s wall\n",
               static_cast<long long>(quakes), static_cast<long long>(w.stepsTaken()), wall);
  if (out != stdout) std::fclose(out);
  return 0;
}

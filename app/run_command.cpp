// rubble run SCENE [--quakes N] [--out DIR] [--set key=value ...] [--resume] [--force]
//                  [--frames-quakes 10,11 [--frames-every 0.05s]] [--frames-contacts] [--no-frames]

#include <cstdio>
#include <filesystem>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_recorder.h"
#include "app/run_session.h"
#include "app/scene_args.h"

namespace rubble::app {
namespace {

const std::vector<OptionSpec> kRunOptions = {
    {"quakes", true, false, "quakes to run after the initial collapse (default 50)"},
    {"out", true, false, "run directory (default runs/<scene name>)"},
    {"set", true, true, "override a scene key: --set contact.mu=0.5 (repeatable)"},
    {"backend", true, false, "physics backend, same as --set backend=NAME"},
    {"resume", false, false, "continue the run in --out from its checkpoint"},
    {"force", false, false, "replace an existing run in --out"},
    {"checkpoint-seconds", true, false, "wall seconds between checkpoints (default 10)"},
    {"frames-quakes", true, false, "also record frames through these quakes: 10,11 or 10-12"},
    {"frames-every", true, false, "interval of those frames (default 0.05s)"},
    {"frames-contacts", false, false, "record contact forces with every frame (force chains)"},
    {"no-frames", false, false, "record no trajectory (then no pictures or movies)"},
    {"help", false, false, "show this help"},
};

// The trajectory's frame plan from --frames-* and --no-frames.
sim::Result<FramePlan> framePlanFromArgs(const Args& args) {
  FramePlan plan;
  plan.enabled = !args.has("no-frames");
  plan.contacts = args.has("frames-contacts");
  if (args.has("frames-every") && !args.has("frames-quakes"))
    return sim::Error{
        "--frames-every needs --frames-quakes (which quakes to record in slow motion)"};
  if (args.has("frames-quakes")) {
    auto list = parseQuakeList(args.get("frames-quakes"), "--frames-quakes");
    if (!list) return list.error();
    plan.quakes = *list;
    auto every = parseSeconds(args.get("frames-every", "0.05s"), "--frames-every");
    if (!every) return every.error();
    plan.everySeconds = *every;
  }
  if (!plan.enabled && (args.has("frames-quakes") || args.has("frames-contacts")))
    return sim::Error{"--no-frames contradicts --frames-quakes and --frames-contacts"};
  return plan;
}

}  // namespace

int runCommand(const std::vector<std::string>& argv) {
  Args parsed;
  if (auto exit = parseCommand("run", kRunOptions, argv,
                               "usage: rubble run SCENE [options]\n"
                               "       rubble run --resume --out DIR [--quakes N]\n",
                               parsed))
    return *exit;
  const Args* args = &parsed;
  RunRequest req;
  req.resume = args->has("resume");
  req.force = args->has("force");
  auto quakes = args->getInt("quakes", 50, 0, 100000000);
  auto cps = args->getDouble("checkpoint-seconds", 10.0, 0.0, 1e6);
  if (!quakes || !cps) {
    std::fprintf(stderr, "rubble run: %s\n",
                 (!quakes ? quakes.error() : cps.error()).message.c_str());
    return kExitUsage;
  }
  req.quakes = *quakes;
  req.checkpointSeconds = *cps;
  auto frames = framePlanFromArgs(*args);
  if (!frames) {
    std::fprintf(stderr, "rubble run: %s\n", frames.error().message.c_str());
    return kExitUsage;
  }
  req.frames = *frames;
  if (req.resume) {
    if (!args->has("out") || !args->positional.empty() || args->has("set")) {
      std::fprintf(stderr,
                   "rubble run --resume takes --out DIR and no SCENE or --set: the "
                   "checkpoint holds the scene\n");
      return kExitUsage;
    }
    for (const char* o : {"frames-quakes", "frames-every", "frames-contacts", "no-frames"})
      if (args->has(o)) {
        std::fprintf(stderr,
                     "rubble run --resume takes no --%s: the trajectory holds the "
                     "recording plan\n",
                     o);
        return kExitUsage;
      }
    req.outDir = args->get("out");
  } else {
    if (args->positional.size() != 1) {
      std::fprintf(stderr, "rubble run: expected one SCENE file, got %zu (see --help)\n",
                   args->positional.size());
      return kExitUsage;
    }
    std::vector<std::string> sets = args->all("set");
    if (args->has("backend")) sets.push_back("backend=" + args->get("backend"));
    auto scene = loadSceneWithOverrides(args->positional[0], sets);
    if (!scene) {
      std::fprintf(stderr, "rubble run: %s\n", scene.error().message.c_str());
      return kExitUsage;
    }
    req.scene = *scene;
    req.sceneSource = args->positional[0];
    req.outDir = args->get("out", "runs/" + scene->name);
  }
  auto out = executeRun(req);
  if (!out) {
    std::fprintf(stderr, "rubble run: %s\n", out.error().message.c_str());
    return kExitUsage;
  }
  const auto& rows = out->series;
  if (!rows.empty()) {
    std::printf("quake  time[s]      psi      Psi   kinetic[J]  contacts\n");
    const std::size_t stride = rows.size() > 60 ? rows.size() / 50 : 1;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i % stride != 0 && i + 1 != rows.size()) continue;
      const auto& r = rows[i];
      std::printf("%5lld %8.1f %8.5f %8.5f %12.4e %9lld\n", static_cast<long long>(r.quake), r.time,
                  r.psi, r.bigPsi, r.kinetic, static_cast<long long>(r.contacts));
    }
  }
  std::printf("%s: %lld steps in %.2f s wall (%.2f us/step); files in %s\n",
              out->completed ? "completed" : (out->interrupted ? "interrupted" : "stopped"),
              static_cast<long long>(out->steps), out->wallSeconds, out->usPerStep(),
              req.outDir.c_str());
  if (!out->failure.empty()) {
    std::fprintf(stderr,
                 "rubble run: health check failed: %s\nseries so far and summary written "
                 "to %s; checkpoint.bin holds the last period end before it\n",
                 out->failure.c_str(), req.outDir.c_str());
    return kExitFailure;
  }
  return out->interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace rubble::app

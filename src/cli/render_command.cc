// rfptbench render: several controllers on one scenario, one panel each, to
// MP4.
#include <cctype>
#include <cmath>
#include <cstdio>

#include "cli/commands.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "experiment/load_scenario.h"
#include "experiment/parallel.h"
#include "io/atomic_file.h"
#include "render/render_video.h"
#include "render/scene.h"
#include "sim/episode.h"
#include "sim/stop.h"

namespace rfpt::cli {
namespace {

struct RenderOptions {
  std::string scenario = "nominal";
  std::string controllers = "pd,aidcr,rfpt-maidcr";
  std::string out;
  std::string quality = "high";
  double duration = 0;
  double speed = 1.0;
  render::VideoOptions video;
  std::vector<std::string> sets;
  int jobs = DefaultJobs();
};

constexpr long kMaxFrames = 216000;

// One panel: `controller`'s episode on `scenario` up to the last of `frames`
// frames. Frame k shows simulated time k·speed/fps, i.e. the state at the
// start of that cycle, and the Fd_n the episode's disturbance model made for
// it (none once the episode has stopped: a diverged one stays where it
// stopped).
EpisodeResult SimulatePanel(const Scenario& scenario,
                            const std::string& controller, long frames,
                            double speed, int fps, render::PanelTrack& track) {
  Episode episode(scenario, MakeController(scenario, controller));
  const double h = episode.timestep();
  const long total = episode.total_cycles();
  track.frames.reserve(static_cast<size_t>(frames));
  long frame = 0;
  for (long n = 0; n < total && frame < frames; ++n) {
    const bool sampled =
        n == std::lround(static_cast<double>(frame) * speed / fps / h);
    if (sampled) {
      ThrowIfStopRequested();
      const double t = static_cast<double>(n) * h;
      render::PanelSample s(episode.plant().dof());
      s.t = t;
      s.q = episode.q();
      s.q_nominal = scenario.nominal.At(t).q;
      s.e = s.q_nominal - s.q;
      track.frames.push_back(s);
      ++frame;
    }
    const bool runs_cycle_n = episode.cycle() == n && !episode.done();
    episode.Step();
    if (sampled && runs_cycle_n) {
      track.frames.back().fd = episode.last_disturbance();
    }
  }
  return episode.Result();
}

bool IsMp4Name(const std::filesystem::path& out) {
  std::string ext = out.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(c));
  return ext == ".mp4";
}

int Render(RenderOptions opt) {
  const std::vector<std::string> controllers =
      ParseControllerList(opt.controllers);
  if (opt.quality != "draft" && opt.quality != "high") {
    throw std::invalid_argument("--quality must be draft or high, got \"" +
                                opt.quality + "\"");
  }
  opt.video.quality =
      opt.quality == "draft" ? render::Quality::kDraft : render::Quality::kHigh;
  std::vector<ScenarioOverride> overrides;
  for (const std::string& s : opt.sets) overrides.push_back(ParseOverride(s));
  Scenario scenario =
      LoadScenarioFile(ResolveScenario(opt.scenario), overrides);
  ApplyDuration(scenario, opt.duration, kDefaultMaxCycles);
  // Every frame's samples are kept until encoding: bound their number.
  const double frames_wanted =
      std::floor(scenario.duration * opt.video.fps / opt.speed + 1e-9);
  if (!(frames_wanted <= kMaxFrames)) {
    char msg[300];
    std::snprintf(msg, sizeof(msg),
                  "%.3g frames (%g s × %d fps / speed %g) are more than the "
                  "limit of %ld (2 h of video at 30 fps): raise --speed or "
                  "shorten --duration",
                  frames_wanted, scenario.duration, opt.video.fps, opt.speed,
                  kMaxFrames);
    throw std::invalid_argument(msg);
  }
  if (frames_wanted < 1) {
    throw std::invalid_argument(
        "no frame to render: duration × fps / speed is below 1");
  }
  if (!IsMp4Name(opt.out)) {
    throw std::invalid_argument("-o " + opt.out +
                                ": the video is MP4 (H.264); give the file "
                                "name the extension .mp4");
  }
  // Fail on bad sizes or an unwritable file before simulating anything.
  render::ValidateOptions(opt.video);
  const std::filesystem::path folder =
      std::filesystem::path(opt.out).parent_path();
  if (!folder.empty())
    EnsureWritableDirectory(folder);  // like --out of compare
  render::CheckOutputWritable(opt.out);

  // The panels' episodes are independent: each runs on a thread of its own
  // (up to --jobs), builds and steps its episode there, and fills its track.
  const long frames = static_cast<long>(frames_wanted);
  std::vector<render::PanelTrack> tracks(controllers.size());
  std::vector<EpisodeResult> results(controllers.size());
  ForEachOnThreads(controllers.size(), opt.jobs, [&](size_t i) {
    tracks[i].label = controllers[i];
    results[i] = SimulatePanel(scenario, controllers[i], frames, opt.speed,
                               opt.video.fps, tracks[i]);
  });
  render::ShareErrorScale(tracks);

  const render::VideoStats stats = render::RenderVideo(
      *render::LoadScene(scenario.plant), tracks, opt.video, opt.out);
  std::printf(
      "wrote %s: %ld frames, %dx%d at %d fps (%.1f s of video), %s quality; "
      "rendered and encoded at %.1f frames/s\n",
      opt.out.c_str(), stats.frames, opt.video.width, opt.video.height,
      opt.video.fps, static_cast<double>(stats.frames) / opt.video.fps,
      opt.quality.c_str(), stats.encode_fps);
  int status = kOk;
  for (const EpisodeResult& r : results) {
    if (r.diverged_at) {
      std::fprintf(stderr,
                   "rfptbench: %s on %s diverged at t = %.4f s (%s); its panel "
                   "stops there\n",
                   r.controller.c_str(), r.scenario.c_str(), *r.diverged_at,
                   r.diverged_reason.c_str());
      status = kDiverged;
    }
  }
  return status;
}

}  // namespace

Command AddRenderCommand(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* sub =
      app.add_subcommand("render",
                         "Render controllers side by side on one scenario to "
                         "an H.264 MP4 (headless, OSMesa)");
  sub->add_option("-s,--scenario", opt->scenario, "Scenario name or .toml path")
      ->capture_default_str();
  sub->add_option("-c,--controllers", opt->controllers,
                  "Comma-separated controllers, one panel each")
      ->capture_default_str();
  sub->add_option("-o,--out", opt->out, "The .mp4 file to write")->required();
  sub->add_option("--width", opt->video.width, "Frame width in pixels (even)")
      ->capture_default_str();
  sub->add_option("--height", opt->video.height,
                  "Frame height in pixels (even)")
      ->capture_default_str();
  sub->add_option("--fps", opt->video.fps, "Frames per second of video")
      ->capture_default_str();
  sub->add_option("--quality", opt->quality,
                  "draft (no antialiasing/shadows) or high")
      ->capture_default_str();
  sub->add_option("--speed", opt->speed,
                  "Simulated seconds per second of video")
      ->capture_default_str()
      ->check(PositiveSeconds());
  sub->add_option("--duration", opt->duration,
                  "Render only the first T seconds")
      ->check(PositiveSeconds());
  sub->add_option("--set", opt->sets, "Override a scenario key (repeatable)");
  sub->add_option("-j,--jobs", opt->jobs,
                  "Panels simulated in parallel before rendering")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  return {sub, [opt] { return Render(*opt); }};
}

}  // namespace rfpt::cli

// The rendering library against its contract (issue 6): the MP4 decodes back as
// written, frames show the plant, a tracking error is visible, and failures
// leave no file behind.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "plant/mujoco_errors.h"
#include "plants/registry.h"
#include "render/error_range.h"
#include "render/frame_pipeline.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/scene.h"
#include "render/temp_output.h"
#include "render/tests/video_probe.h"
#include "tests/test_util.h"

namespace rfpt::render {
namespace {

namespace fs = std::filesystem;
using testing_util::ScratchDir;

// A plausible run: the method §3 nominal trajectory, a small oscillating error,
// and an optional disturbance window in the middle.
PanelTrack MakeTrack(const std::string& label, int frames, int fps,
                     double error_scale, bool disturbed) {
  PanelTrack track;
  track.label = label;
  for (int k = 0; k < frames; ++k) {
    PanelSample s(2);
    s.t = static_cast<double>(k) / fps;
    s.q_nominal =
        AxisValues(std::sin(s.t) + 0.3 * std::sin(2.3 * s.t),
                   0.8 * std::cos(1.7 * s.t) + 0.2 * std::sin(3.1 * s.t));
    s.e = error_scale * AxisValues(std::sin(5 * s.t), std::cos(4 * s.t));
    s.q = s.q_nominal - s.e;
    if (disturbed && s.t >= 0.3 && s.t < 0.7)
      s.fd = AxisValues(30 * std::sin(3 * s.t), -40);
    track.frames.push_back(s);
  }
  track.error_top = std::pow(
      10.0, std::ceil(std::log10(ChooseErrorRange(track.frames)) - 1e-9));
  return track;
}

// Every file in `dir`, so a test can see a temporary file left behind.
std::vector<fs::path> Files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    files.push_back(entry.path());
  return files;
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plant_ = LoadScene(LoadPlant(testing_util::ShippedModel()));
  }
  static void TearDownTestSuite() { plant_.reset(); }

  static std::vector<PanelTrack> TwoTracks(int frames, int fps) {
    return {MakeTrack("pd", frames, fps, 0.05, true),
            MakeTrack("rfpt-maidcr", frames, fps, 2e-4, true)};
  }

  static std::shared_ptr<const PlantModel> plant_;
};
std::shared_ptr<const PlantModel> RenderTest::plant_;

constexpr VideoOptions kSmall{640, 240, 30, Quality::kDraft};

TEST_F(RenderTest, ClipDecodesAsH264Yuv420pWithExactFramesAndDuration) {
  const fs::path out = ScratchDir("clip") / "clip.mp4";
  VideoOptions options = kSmall;
  options.quality = Quality::kHigh;
  const VideoStats stats =
      RenderVideo(*plant_, TwoTracks(30, 30), options, out);
  EXPECT_EQ(stats.frames, 30);
  EXPECT_GT(stats.seconds, 0);
  EXPECT_GT(stats.encode_fps, 0);

  const testing::VideoProbe p = testing::ProbeVideo(out);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pix_fmt, "yuv420p");
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 240);
  EXPECT_EQ(p.decoded_frames, 30);
  EXPECT_EQ(p.stream_frames, 30);
  EXPECT_DOUBLE_EQ(p.fps, 30);
  EXPECT_NEAR(p.duration, 1.0, 1.0 / 30);
  EXPECT_TRUE(p.moov_before_mdat) << "+faststart puts the index first";
  EXPECT_EQ(Files(out.parent_path()), std::vector<fs::path>{out})
      << "no temporary file left";
}

TEST_F(RenderTest, DecodedFrameIsNotBlank) {
  const fs::path out = ScratchDir("not_blank") / "clip.mp4";
  RenderVideo(*plant_, TwoTracks(10, 30), kSmall, out);
  const testing::VideoProbe p = testing::ProbeVideo(out, 5);
  ASSERT_EQ(p.luma.size(), 640u * 240u);
  double mean = 0;
  for (const auto y : p.luma) mean += y;
  mean /= static_cast<double>(p.luma.size());
  double variance = 0;
  for (const auto y : p.luma) variance += (y - mean) * (y - mean);
  variance /= static_cast<double>(p.luma.size());
  EXPECT_GT(variance, 200) << "luma mean " << mean;
}

// Which pixels of a scene band show a block's colour: oscillator 1's blue or
// oscillator 2's orange (solid, or its translucent ghost over dark floor).
enum class Block { kBlue, kOrange };
// A frame as FrameRenderer reads it back (BGRA, rows bottom-up).
using Frame = std::vector<unsigned char>;
Frame BlankFrame(int width, int height) {
  return Frame(FrameBytes(width, height));
}
struct Rgb {
  int r, g, b;
};
// The pixel in column x, row y (0 = bottom).
Rgb PixelAt(const Frame& frame, int width, int x, int y) {
  const unsigned char* p =
      &frame[kBytesPerPixel * (static_cast<std::size_t>(y) * width + x)];
  return {p[2], p[1], p[0]};
}

std::vector<bool> ColourMask(const Frame& frame, int width,
                             const mjrRect& scene, Block block) {
  std::vector<bool> mask(static_cast<std::size_t>(scene.width) * scene.height);
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const auto [r, g, b] =
          PixelAt(frame, width, x + scene.left, y + scene.bottom);
      mask[static_cast<std::size_t>(y) * scene.width + x] =
          block == Block::kBlue ? (b > 100 && r < 90 && b > r + 80 && g < b)
                                : (r > 120 && b < 70 && r > b + 80 && g < r);
    }
  }
  return mask;
}

// Mean column (within the band) and count of the pixels where `in` is set and
// `out` is not.
struct Centroid {
  double x = 0;
  long count = 0;
};
Centroid Where(const std::vector<bool>& in, const std::vector<bool>& out,
               int band_width) {
  Centroid c;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] && !out[i]) {
      c.x += static_cast<double>(i % band_width);
      ++c.count;
    }
  }
  if (c.count > 0) c.x /= static_cast<double>(c.count);
  return c;
}

TEST_F(RenderTest, SamplesOfTheWrongSizeAreRefusedUpFront) {
  PanelTrack track;
  track.label = "short";
  track.frames.assign(2, PanelSample(1));  // the plant has two axes
  try {
    FrameRenderer renderer(*plant_, {track}, 64, 48, Quality::kDraft);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("track 'short' frame 0"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RenderTest, BodyFarFromItsGhostMovesAwayFromTheGhostsPixels) {
  // Frame 0: both bodies on their ghosts at the origin. Frame 1: oscillator 1
  // is 1 m to the right of its ghost. The errors shown stay zero so the text
  // and plot do not change.
  PanelTrack track;
  track.label = "forced";
  track.error_top = 1e-3;
  track.frames.assign(2, PanelSample(2));
  track.frames[1].t = 1.0 / 30;
  track.frames[1].q = AxisValues(1.0, 0.0);
  const std::vector<PanelTrack> tracks = {track, track};

  // Two 320-pixel panels, tall enough for a clear view.
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  FrameRenderer renderer(*plant_, tracks, kWidth, kHeight, Quality::kDraft);
  Frame together = BlankFrame(kWidth, kHeight);
  Frame apart = BlankFrame(kWidth, kHeight);
  renderer.Render(0, together.data());
  renderer.Render(1, apart.data());

  const mjrRect scene = renderer.layout(0).scene;
  ASSERT_GT(scene.height, 20);
  const int w = scene.width;
  const std::vector<bool> none(static_cast<std::size_t>(w) * scene.height);
  const auto blue0 = ColourMask(together, kWidth, scene, Block::kBlue);
  const auto blue1 = ColourMask(apart, kWidth, scene, Block::kBlue);
  const Centroid origin = Where(blue0, none, w);
  const Centroid moved = Where(blue1, blue0, w);  // blue only once apart
  std::vector<bool> stayed(blue0.size());         // blue in both frames
  for (std::size_t i = 0; i < stayed.size(); ++i)
    stayed[i] = blue0[i] && blue1[i];
  const Centroid ghost = Where(stayed, none, w);
  ASSERT_GT(origin.count, 30) << "oscillator 1 is visible";
  ASSERT_GT(moved.count, 30) << "the body shows up elsewhere";
  // The camera's x axis is the world's: +1 m on the slide is to the right.
  EXPECT_GT(moved.x - origin.x, 30)
      << "body from column " << origin.x << " to " << moved.x;
  EXPECT_GT(ghost.count, 10) << "the ghost stayed visible at the origin";
  EXPECT_NEAR(ghost.x, origin.x, 5);

  const Centroid orange0 =
      Where(ColourMask(together, kWidth, scene, Block::kOrange), none, w);
  const Centroid orange1 =
      Where(ColourMask(apart, kWidth, scene, Block::kOrange), none, w);
  ASSERT_GT(orange0.count, 30) << "oscillator 2 is visible";
  EXPECT_NEAR(orange1.x, orange0.x, 1.0) << "oscillator 2 stayed on its ghost";
  EXPECT_NEAR(origin.x, orange0.x, 3.0) << "at q = qN = 0 both sit at x = 0";
}

// The encoder gets the renderer's pixels in the order they are stored: in the
// decoded video, oscillator 1's blue pixels carry blue chroma (Cb above grey,
// Cr below) and oscillator 2's orange ones the opposite (a swap of the red and
// blue channels would turn both around).
TEST_F(RenderTest, TheVideoKeepsTheBlocksColours) {
  PanelTrack track;
  track.label = "still";
  track.error_top = 1e-3;
  track.frames.assign(3, PanelSample(2));
  for (int k = 0; k < 3; ++k) track.frames[k].t = k / 30.0;
  const std::vector<PanelTrack> tracks = {track, track};
  constexpr VideoOptions kOptions{640, 480, 30, Quality::kDraft};
  Frame rendered = BlankFrame(kOptions.width, kOptions.height);
  mjrRect scene;
  {
    FrameRenderer renderer(*plant_, tracks, kOptions.width, kOptions.height,
                           Quality::kDraft);
    renderer.Render(0, rendered.data());
    scene = renderer.layout(0).scene;
  }
  const fs::path out = ScratchDir("colours") / "still.mp4";
  RenderVideo(*plant_, tracks, kOptions, out);
  const testing::VideoProbe p = testing::ProbeVideo(out, 0);
  ASSERT_EQ(p.cb.size(), 320u * 240u);

  // Mean Cb and Cr of the decoded frame over the block's pixels.
  auto chroma_of = [&](Block block) {
    const std::vector<bool> mask =
        ColourMask(rendered, kOptions.width, scene, block);
    double cb = 0, cr = 0;
    long n = 0;
    for (int y = 0; y < scene.height; ++y) {
      for (int x = 0; x < scene.width; ++x) {
        if (!mask[static_cast<std::size_t>(y) * scene.width + x]) continue;
        const int column = x + scene.left;
        const int row = kOptions.height - 1 - (y + scene.bottom);  // top-down
        const std::size_t i =
            static_cast<std::size_t>(row / 2) * (kOptions.width / 2) +
            column / 2;
        cb += p.cb[i];
        cr += p.cr[i];
        ++n;
      }
    }
    EXPECT_GT(n, 30) << "the block is visible";
    const auto count = static_cast<double>(std::max(n, 1L));
    return std::pair{cb / count, cr / count};
  };
  const auto [blue_cb, blue_cr] = chroma_of(Block::kBlue);
  EXPECT_GT(blue_cb, 128 + 15);
  EXPECT_LT(blue_cr, 128);
  const auto [orange_cb, orange_cr] = chroma_of(Block::kOrange);
  EXPECT_GT(orange_cr, 128 + 15);
  EXPECT_LT(orange_cb, 128);
}

// Where in a scene band `pick(r, g, b)` holds: mean row (0 = bottom) as x,
// mean column, the rows' span, and the count.
struct Blob : Centroid {
  double column = 0;
  int row_min = 1 << 30, row_max = -1;
};
template <class Pick>
Blob RowsWhere(const Frame& frame, int width, const mjrRect& scene, Pick pick) {
  Blob c;
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const Rgb p = PixelAt(frame, width, x + scene.left, y + scene.bottom);
      if (pick(p.r, p.g, p.b)) {
        c.x += y;
        c.column += x;
        c.row_min = std::min(c.row_min, y);
        c.row_max = std::max(c.row_max, y);
        ++c.count;
      }
    }
  }
  if (c.count > 0) {
    c.x /= static_cast<double>(c.count);
    c.column /= static_cast<double>(c.count);
  }
  return c;
}

// The arm (method §8.2): its links are drawn where the joints put them, its
// ghost where the nominal trajectory does, and a disturbance torque as an
// arrow along the way it turns the link.
TEST(ArmRender, LinksGhostAndTorqueArrowFollowTheSamples) {
  const auto arm =
      LoadScene(LoadPlant(testing_util::ShippedModel("planar_arm2.xml")));
  PanelTrack track;
  track.label = "arm";
  track.error_top = 1e-3;
  track.frames.assign(4, PanelSample(2));
  for (int k = 0; k < 4; ++k) track.frames[k].t = k / 30.0;
  // 0: arm and ghost along +x. 1: the ghost raised to vertical. 2: the arm
  // raised, the ghost along +x. 3: as 0, with a shoulder torque.
  track.frames[1].q_nominal = AxisValues(M_PI / 2, 0.0);
  track.frames[2].q = AxisValues(M_PI / 2, 0.0);
  track.frames[3].fd = AxisValues(40.0, 0.0);
  constexpr int kWidth = 480, kHeight = 640;
  const std::vector<PanelTrack> tracks = {track};  // outlives the renderer
  FrameRenderer renderer(*arm, tracks, kWidth, kHeight, Quality::kDraft);
  std::vector<Frame> frames(4, BlankFrame(kWidth, kHeight));
  for (int k = 0; k < 4; ++k) renderer.Render(k, frames[k].data());
  const mjrRect scene = renderer.layout(0).scene;
  ASSERT_GT(scene.height, 40);

  // Link 1's solid blue.
  auto solid_blue = [](int r, int g, int b) {
    return b > 120 && r < 80 && b > r + 90 && g < b;
  };
  const Blob flat = RowsWhere(frames[0], kWidth, scene, solid_blue);
  const Blob ghost_up = RowsWhere(frames[1], kWidth, scene, solid_blue);
  const Blob arm_up = RowsWhere(frames[2], kWidth, scene, solid_blue);
  ASSERT_GT(flat.count, 30) << "link 1 is visible";
  EXPECT_NEAR(ghost_up.x, flat.x, 2.0) << "the ghost moved, not the link";
  EXPECT_GT(arm_up.x - flat.x, 20) << "the raised link is drawn higher";

  // The ghost: pixels that change between frames 0 and 1 lie above the arm.
  Centroid changed;
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const Rgb a =
          PixelAt(frames[0], kWidth, x + scene.left, y + scene.bottom);
      const Rgb b =
          PixelAt(frames[1], kWidth, x + scene.left, y + scene.bottom);
      const int diff =
          std::abs(b.r - a.r) + std::abs(b.g - a.g) + std::abs(b.b - a.b);
      if (diff > 30) {
        changed.x += y;
        ++changed.count;
      }
    }
  }
  ASSERT_GT(changed.count, 30) << "the ghost moved";
  changed.x /= static_cast<double>(changed.count);
  EXPECT_GT(changed.x - flat.x, 20) << "the ghost rose with q1N";

  // A positive shoulder torque turns link 1 up: the red arrow starts at its
  // centre of mass and points up.
  auto red = [](int r, int g, int b) { return r > 150 && g < 70 && b < 70; };
  EXPECT_EQ(RowsWhere(frames[0], kWidth, scene, red).count, 0);
  const Blob arrow = RowsWhere(frames[3], kWidth, scene, red);
  ASSERT_GT(arrow.count, 30) << "the torque arrow is drawn";
  EXPECT_GT(arrow.x - flat.x, 10) << "it points up";
  // It rises from the middle of link 1 (whose blue spans the link).
  EXPECT_NEAR(arrow.column, flat.column, 0.1 * scene.width);
  EXPECT_LE(arrow.row_min, flat.row_max + 3) << "from the link itself";
  EXPECT_GT(arrow.row_max - arrow.row_min, 20) << "a long arrow, upwards";
}

TEST_F(RenderTest, OddSizeIsRejectedAndWritesNothing) {
  const fs::path dir = ScratchDir("odd");
  VideoOptions options = kSmall;
  options.width = 641;
  try {
    RenderVideo(*plant_, TwoTracks(3, 30), options, dir / "odd.mp4");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(),
                 "width and height must be even (yuv420p), got 641x240");
  }
  EXPECT_TRUE(Files(dir).empty());
}

TEST_F(RenderTest, BadRateAndTracksAreRejected) {
  const fs::path out = ScratchDir("bad_args") / "x.mp4";
  VideoOptions options = kSmall;
  options.fps = 0;
  EXPECT_THROW(RenderVideo(*plant_, TwoTracks(3, 30), options, out),
               RenderError);
  EXPECT_THROW(RenderVideo(*plant_, {}, kSmall, out), RenderError);
  std::vector<PanelTrack> uneven = TwoTracks(3, 30);
  uneven[1].frames.pop_back();
  try {
    RenderVideo(*plant_, uneven, kSmall, out);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_STREQ(
        e.what(),
        "tracks differ in length: 'pd' has 3 frames, 'rfpt-maidcr' has 2");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderTest, UnwritableFolderFailsBeforeRenderingAndNamesThePath) {
  const fs::path missing =
      ScratchDir("unwritable") / "no" / "such" / "folder" / "out.mp4";
  for (const fs::path& out : {fs::path("/proc/rfptbench-test.mp4"), missing}) {
    try {
      RenderVideo(*plant_, TwoTracks(3, 30), kSmall, out);
      FAIL() << "no error for " << out;
    } catch (const RenderError& e) {
      EXPECT_EQ(
          std::string(e.what()).rfind("cannot write " + out.string() + ": ", 0),
          0)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_THROW(CheckOutputWritable(missing), RenderError);
  const fs::path folder = ScratchDir("is_a_folder");
  try {
    RenderVideo(*plant_, TwoTracks(3, 30), kSmall, folder);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + folder.string() + ": is a directory");
  }
}

// Runs a render whose writes fail after `limit` bytes (RLIMIT_FSIZE, so the
// kernel refuses them with EFBIG) in a child process, and exits 0 if it failed
// with a RenderError.
void RenderWithFileSizeLimit(const PlantModel& plant,
                             const std::vector<PanelTrack>& tracks,
                             const fs::path& out, rlim_t limit) {
  InstallMujocoErrorHandlers();
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit r{limit, limit};
  setrlimit(RLIMIT_FSIZE, &r);
  try {
    RenderVideo(plant, tracks, kSmall, out);
  } catch (const RenderError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(0);
  }
  std::exit(1);
}

TEST_F(RenderTest, FailingEncodeLeavesNoFile) {
  const fs::path dir = ScratchDir("encode_fails");
  const fs::path out = dir / "out.mp4";
  EXPECT_EXIT(RenderWithFileSizeLimit(*plant_, TwoTracks(30, 30), out, 4096),
              ::testing::ExitedWithCode(0),
              "cannot write .*out.mp4: .*File too large");
  EXPECT_TRUE(Files(dir).empty()) << "neither the video nor its temporary file";
}

TEST_F(RenderTest, FailingEncodeKeepsThePreviousVideo) {
  const fs::path dir = ScratchDir("encode_fails_keeps");
  const fs::path out = testing_util::WriteFile(dir / "out.mp4", "previous");
  EXPECT_EXIT(RenderWithFileSizeLimit(*plant_, TwoTracks(30, 30), out, 4096),
              ::testing::ExitedWithCode(0), "cannot write");
  EXPECT_EQ(Files(dir), std::vector<fs::path>{out});
  EXPECT_EQ(testing_util::ReadFile(out), "previous");
}

TEST_F(RenderTest, TheRenderThreadDeliversTheFramesInOrder) {
  const std::vector<PanelTrack> tracks = TwoTracks(6, 30);
  constexpr int kWidth = 320;
  constexpr int kHeight = 240;
  std::vector<Frame> expected(6, BlankFrame(kWidth, kHeight));
  {
    FrameRenderer renderer(*plant_, tracks, kWidth, kHeight, Quality::kDraft);
    for (std::size_t f = 0; f < expected.size(); ++f)
      renderer.Render(f, expected[f].data());
  }
  const PipelineSettings settings{kWidth, kHeight, Quality::kDraft};
  std::vector<std::size_t> order;
  RenderFramesInOrder(
      *plant_, tracks, settings, [&](std::size_t f, const unsigned char* bgra) {
        order.push_back(f);
        EXPECT_TRUE(std::equal(expected[f].begin(), expected[f].end(), bgra))
            << "frame " << f;
      });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST_F(RenderTest, AnErrorInTheConsumerStopsTheRenderThread) {
  const PipelineSettings settings{320, 240, Quality::kDraft};
  int calls = 0;
  EXPECT_THROW(RenderFramesInOrder(*plant_, TwoTracks(20, 30), settings,
                                   [&](std::size_t f, const unsigned char*) {
                                     ++calls;
                                     if (f == 2)
                                       throw RenderError("sink failed");
                                   }),
               RenderError);
  EXPECT_EQ(calls, 3);
}

TEST_F(RenderTest, AnErrorInTheRenderThreadReachesTheCaller) {
  const PipelineSettings settings{2 * 16384, 16, Quality::kDraft};
  int calls = 0;
  try {
    RenderFramesInOrder(*plant_, TwoTracks(3, 30), settings,
                        [&](std::size_t, const unsigned char*) { ++calls; });
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot create the GL context: ", 0),
              0)
        << e.what();
  }
  EXPECT_EQ(calls, 0);
}

TEST_F(RenderTest, OversizeIsRejectedAndAGlFailureIsARenderError) {
  const fs::path dir = ScratchDir("too_wide");
  VideoOptions options = kSmall;
  options.width = 2 * 16384;
  options.height = 16;
  try {
    RenderVideo(*plant_, TwoTracks(3, 30), options, dir / "wide.mp4");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(),
                 "width and height must be at most 16384, got 32768x16");
  }
  EXPECT_TRUE(Files(dir).empty());
  // Past the validation, GL itself refuses such a framebuffer.
  try {
    FrameRenderer renderer(*plant_, TwoTracks(3, 30), options.width,
                           options.height, Quality::kDraft);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot create the GL context: ", 0),
              0)
        << e.what();
  }
}

TEST(TempOutputTest, RemovesItsFileUnlessCommitted) {
  const fs::path dir = ScratchDir("temp_output");
  fs::path temp;
  {
    TempOutput t(dir / "a.mp4");
    temp = t.temp_path();
    EXPECT_EQ(temp.parent_path(), dir);
    EXPECT_TRUE(fs::exists(temp));
  }
  EXPECT_FALSE(fs::exists(temp));
  {
    TempOutput t(dir / "a.mp4");
    testing_util::WriteFile(t.temp_path(), "video");
    t.Commit();
  }
  EXPECT_EQ(Files(dir), std::vector<fs::path>{dir / "a.mp4"});
  EXPECT_EQ(testing_util::ReadFile(dir / "a.mp4"), "video");
}

TEST(ErrorRangeTest, IgnoresTheStartUpTransient) {
  std::vector<PanelSample> frames(100);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    frames[k].e = AxisValues(
        k < 10 ? 0.5 : 3e-4 * std::sin(0.3 * static_cast<double>(k)), 1e-4);
  }
  const double range = ChooseErrorRange(frames);
  EXPECT_GE(range, 3e-4 * 0.99);
  EXPECT_LE(range, 1e-3);
  EXPECT_DOUBLE_EQ(range, 5e-4);  // 1.2 x ~3e-4, rounded up to 5e-4
}

TEST(ErrorRangeTest, HasAFloorAndIgnoresNonFiniteErrors) {
  std::vector<PanelSample> frames(20);
  EXPECT_DOUBLE_EQ(ChooseErrorRange(frames, 1e-5), 1e-5);
  for (auto& f : frames) f.e = AxisValues(NAN, 1e-2);
  EXPECT_DOUBLE_EQ(ChooseErrorRange(frames), 2e-2);
  EXPECT_DOUBLE_EQ(ChooseErrorRange({}, 1e-4), 1e-4);
}

// Panels whose errors differ by ×250 (the paper's pd against rfpt-maidcr)
// share one log scale whose top covers the larger.
TEST(ErrorRangeTest, PanelsShareOneLogScale) {
  std::vector<PanelTrack> tracks(2);
  for (int i = 0; i < 2; ++i) {
    tracks[i].frames.resize(100);
    for (std::size_t k = 0; k < 100; ++k) {
      const double scale = i == 0 ? 0.5 : 2e-3;
      tracks[i].frames[k].e =
          AxisValues(scale * std::sin(0.3 * static_cast<double>(k)), 0.0);
    }
  }
  ShareErrorScale(tracks);
  EXPECT_EQ(tracks[0].error_top, tracks[1].error_top);
  EXPECT_DOUBLE_EQ(tracks[0].error_top, 1.0);  // 1.2 × 0.5, up to a decade
  tracks.pop_back();
  for (auto& f : tracks[0].frames) f.e *= 2e-3;  // now at most 1e-3 m
  ShareErrorScale(tracks);
  EXPECT_DOUBLE_EQ(tracks[0].error_top, 1e-2);  // 2e-3 (rounded) → 1e-2
}

}  // namespace
}  // namespace rfpt::render

// Renderer tests: pixel checks on a tiny scene, a golden image within a tolerance, PNG round trip,
// determinism, the snapshot API and the stub's message. Skipped when built without OSMesa.
//
// Regenerate the golden image (after an intended change of the look, then view it):
//   OCCNAV_UPDATE_GOLDEN=1 build-render/tests/test_render --gtest_filter='*Golden*'
// writes tests/data/golden/render_demo_256.png. OCCNAV_RENDER_DUMP=DIR also writes the images
// the tests render into DIR, for looking at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "demo_scene.hpp"
#include "occnav/core/process.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/render/figures.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/render/video.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;

const std::string kGolden = std::string(OCCNAV_TEST_DATA) + "/golden/render_demo_256.png";

#define REQUIRE_RENDERER(r)                                              \
  auto r = make_renderer();                                              \
  if (!r->available()) GTEST_SKIP() << r->description();

int channel_distance(Rgba a, Rgba b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

void maybe_dump(const Image& image, const std::string& name) {
  if (const char* dir = std::getenv("OCCNAV_RENDER_DUMP")) write_png(std::string(dir) + "/" + name, image);
}

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("occnav-test-render-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A tiny scene: robot at the origin, one visible box ahead, one hidden box behind-left, nothing
// else (no overlays) — so every pixel's colour is known.
struct TinyScene {
  Scenario scenario;
  RecordedStep step;
  RenderOptions options;
  TinyScene() {
    scenario.robot.goal = {30.0, 30.0};  // far outside the window
    scenario.reference_path = {{-20.0, -20.0}, {-19.0, -20.0}};
    step.pose = {{0.0, 0.0}, 0.0};
    step.obstacles.push_back({{{3.0, 0.0}, {1.5, 1.5}, 0.0}, true, false});
    step.obstacles.push_back({{{-3.0, 2.5}, {1.5, 1.5}, 0.3}, false, true});
    options.width = 96;
    options.height = 64;
    options.view = ViewWindow{{0.0, 0.0}, 12.0};  // 8 px/m, y spans ±4 m
    options.legend = options.scale_bar = options.time_label = options.grid = false;
  }
  SnapshotScene scene() const { return {scenario, step, {}}; }
};

// Pixel of world point p for the tiny scene's view.
std::pair<int, int> pixel_of(Vec2 p) { return {static_cast<int>(48 + p.x * 8), static_cast<int>(32 - p.y * 8)}; }

TEST(Render, PixelsOfTinyScene) {
  REQUIRE_RENDERER(renderer);
  TinyScene t;
  const Image img = renderer->render(t.scene(), t.options);
  maybe_dump(img, "tiny.png");
  ASSERT_EQ(img.width, 96);
  ASSERT_EQ(img.height, 64);
  ASSERT_EQ(img.rgba.size(), 96u * 64u * 4u);
  const auto at = [&](Vec2 p) {
    const auto [x, y] = pixel_of(p);
    return img.at(x, y);
  };
  // The robot's body colour between its wheels, slightly behind the centre (no arrow: v = 0).
  EXPECT_LE(channel_distance(at({-0.05, 0.0}), palette::kRobot), 6);
  EXPECT_LE(channel_distance(at({3.0, 0.0}), palette::kVisibleObstacle), 6);
  EXPECT_LE(channel_distance(at({-3.0, 2.5}), palette::kHiddenObstacle), 6);
  for (Vec2 p : {Vec2{-5.0, -3.0}, Vec2{5.0, 3.0}, Vec2{0.0, 3.0}, Vec2{3.0, -2.5}})
    EXPECT_EQ(at(p), palette::kBackground) << "at " << p.x << "," << p.y;
  // Every pixel opaque.
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

TEST(Render, FollowsTheRobotByDefault) {
  REQUIRE_RENDERER(renderer);
  TinyScene t;
  t.options.view.reset();
  t.options.follow_extent = 8.0;  // 8 px/m on the 64 px side
  t.options.follow_ahead = 0.0;
  t.step.pose.p = {100.0, 50.0};
  t.step.obstacles.clear();
  const Image img = renderer->render(t.scene(), t.options);
  EXPECT_LE(channel_distance(img.at(47, 32), palette::kRobot), 6);
}

TEST(Render, SameImageTwice) {
  REQUIRE_RENDERER(renderer);
  const Scenario s = test::demo_scenario();
  const RecordedStep st = test::demo_step(s);
  const auto path = test::demo_driven_path();
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  const Image a = renderer->render({s, st, path}, o);
  // A different frame in between must not leak into the next one.
  TinyScene t;
  (void)renderer->render(t.scene(), t.options);
  const Image b = make_renderer()->render({s, st, path}, o);
  EXPECT_EQ(a.rgba, b.rgba);
}

// `occnav render` draws from steps.json: the steps read back must give the same image as the
// steps recorded live.
TEST(Render, ReRenderFromStepsJsonMatchesLive) {
  REQUIRE_RENDERER(renderer);
  const Scenario s = test::demo_scenario();
  EpisodeRecord live;
  live.steps.push_back(test::demo_step(s));
  live.steps.front().t = 8.0 + 1.0 / 3.0;  // a time that is not exact in binary
  EpisodeRecord replay;
  replay.steps = steps_from_json(nlohmann::json::parse(steps_to_json(live).dump()));
  RenderOptions o;
  o.width = 200;
  o.height = 150;
  const auto path = test::demo_driven_path();
  const Image a = renderer->render({s, live.steps.front(), path}, o);
  const Image b = renderer->render({s, replay.steps.front(), path}, o);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Render, PngRoundTrip) {
  REQUIRE_RENDERER(renderer);
  TinyScene t;
  const Image img = renderer->render(t.scene(), t.options);
  const fs::path dir = temp_dir("png");
  const std::string file = (dir / "tiny.png").string();
  write_png(file, img);
  // The signature, then a full decode by libpng.
  std::ifstream in(file, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image back = read_png(file);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_THROW(read_png((dir / "missing.png").string()), InputError);
  std::ofstream(dir / "bad.png") << "not a png";
  EXPECT_THROW(read_png((dir / "bad.png").string()), InputError);
}

TEST(Render, GoldenImage) {
  REQUIRE_RENDERER(renderer);
  const Scenario s = test::demo_scenario();
  const RecordedStep st = test::demo_step(s);
  const auto path = test::demo_driven_path();
  RenderOptions o;
  o.width = 256;
  o.height = 256;
  o.view = ViewWindow{{10.5, 0.0}, 13.0};
  const Image img = renderer->render({s, st, path}, o);
  maybe_dump(img, "golden_candidate.png");
  if (std::getenv("OCCNAV_RENDER_DUMP")) {
    RenderOptions big;  // the default 1024 × 1024 view following the robot
    maybe_dump(renderer->render({s, st, path}, big), "demo_1024.png");
  }
  if (std::getenv("OCCNAV_UPDATE_GOLDEN")) {
    write_png(kGolden, img);
    GTEST_SKIP() << "wrote " << kGolden;
  }
  ASSERT_TRUE(fs::exists(kGolden)) << kGolden << " missing; see the top of this file";
  const Image golden = read_png(kGolden);
  ASSERT_EQ(golden.width, img.width);
  ASSERT_EQ(golden.height, img.height);
  // Tolerance: llvmpipe versions may differ in the last bit of blending and coverage.
  long long sum = 0;
  int large = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int d = channel_distance(img.at(x, y), golden.at(x, y));
      sum += d;
      large += d > 48;
    }
  const double mean = static_cast<double>(sum) / (img.width * img.height);
  EXPECT_LT(mean, 1.0);
  EXPECT_LT(large, img.width * img.height / 200) << "pixels differing by more than 48 levels";
}

TEST(Render, SnapshotsAtTimesAndEvents) {
  REQUIRE_RENDERER(renderer);
  const Scenario s = test::demo_scenario();
  EpisodeRecord rec;
  for (int i = 0; i <= 20; ++i) {
    RecordedStep st = test::demo_step(s);
    st.t = 0.5 * i;
    st.pose.p.x = 0.3 * i;
    rec.steps.push_back(st);
    TraceRow row;
    row.t = st.t;
    row.pose = st.pose;
    rec.trace.push_back(row);
  }
  rec.events.push_back({3.2, EventKind::kFirstSeen, 3, ""});   // a hidden mover
  rec.events.push_back({4.0, EventKind::kFirstSeen, 0, ""});   // a static box: not an event shot
  rec.events.push_back({6.0, EventKind::kCollision, 2, ""});
  SnapshotOptions o;
  o.times = {1.0, 3.0};
  o.events = true;
  o.out_dir = temp_dir("snap").string();
  o.render.width = 128;
  o.render.height = 96;
  const auto files = render_snapshots(s, rec, o);
  // 3.2 s falls on the step at 3.0 s and is merged with the requested time; the static box's
  // first sight is not an event snapshot.
  ASSERT_EQ(files.size(), 3u);
  EXPECT_DOUBLE_EQ(files[0].t, 1.0);
  EXPECT_DOUBLE_EQ(files[1].t, 3.0);
  EXPECT_DOUBLE_EQ(files[2].t, 6.0);
  EXPECT_EQ(files[1].reason, "t=3; first sight of hidden mover box_3");
  EXPECT_EQ(files[2].reason, "collision with box_2");
  EXPECT_EQ(fs::path(files[0].path).filename(), "snapshot_t001.00.png");
  for (const auto& f : files) {
    const Image img = read_png(f.path);
    EXPECT_EQ(img.width, 128);
    EXPECT_EQ(img.height, 96);
  }
  EXPECT_THROW(render_snapshots(s, EpisodeRecord{}, o), InputError);
}

TEST(Render, StepLookupAndDrivenPath) {
  EpisodeRecord rec;
  for (int i = 0; i < 5; ++i) {
    RecordedStep st;
    st.t = 0.1 * i;
    st.pose.p = {static_cast<double>(i), 0.0};
    rec.steps.push_back(st);
  }
  EXPECT_EQ(step_index_at(rec, -1.0), 0);
  EXPECT_EQ(step_index_at(rec, 0.2), 2);
  EXPECT_EQ(step_index_at(rec, 0.25), 2);
  EXPECT_EQ(step_index_at(rec, 9.0), 4);
  EXPECT_EQ(driven_path_until(rec, 2).size(), 3u);
  EXPECT_EQ(step_index_at(EpisodeRecord{}, 1.0), -1);
}

TEST(Render, ParsesTimesAndSizes) {
  EXPECT_EQ(parse_time_list("8,10,13,17"), (std::vector<double>{8, 10, 13, 17}));
  EXPECT_EQ(parse_time_list(" 1.5 "), (std::vector<double>{1.5}));
  EXPECT_THROW(parse_time_list("8,,9"), InputError);
  EXPECT_THROW(parse_time_list("8,x"), InputError);
  EXPECT_THROW(parse_time_list("-1"), InputError);
  int w = 0, h = 0;
  parse_image_size("640x480", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_THROW(parse_image_size("640", w, h), InputError);
  EXPECT_THROW(parse_image_size("8x8", w, h), InputError);
  EXPECT_THROW(parse_image_size("640x480px", w, h), InputError);
}

TEST(Render, RejectsBadSizes) {
  auto renderer = make_renderer();
  TinyScene t;
  t.options.width = 4;
  EXPECT_THROW(renderer->render(t.scene(), t.options), InputError);
}

TEST(Render, StubSaysUnavailable) {
  auto renderer = make_renderer();
#ifdef OCCNAV_HAVE_OSMESA
  EXPECT_TRUE(renderer->available()) << renderer->description();
  EXPECT_NE(renderer->description().find("OSMesa"), std::string::npos);
#else
  EXPECT_FALSE(renderer->available());
  EXPECT_EQ(renderer->description(), "rendering unavailable (built without OSMesa)");
  TinyScene t;
  EXPECT_THROW(renderer->render(t.scene(), t.options), RenderUnavailable);
#endif
}

TEST(Render, VelocityFigure) {
  if (!program_on_path("gnuplot")) GTEST_SKIP() << "gnuplot not on PATH";
  std::vector<VelocitySeries> series(2);
  series[0].label = "CMPC";
  series[1].label = "mpc_worst's";  // underscore and quote must survive
  for (int i = 0; i <= 100; ++i) {
    TraceRow r;
    r.t = 0.1 * i;
    r.v_lon = 1.8 - 0.3 * std::exp(-(r.t - 5) * (r.t - 5));
    r.v_lat = 0.2 * std::sin(r.t);
    series[0].trace.push_back(r);
    r.v_lat *= 2.0;
    series[1].trace.push_back(r);
  }
  const fs::path dir = temp_dir("fig");
  VelocityFigureOptions o;
  o.png_path = (dir / "fig4.png").string();
  o.vector_path = (dir / "fig4.svg").string();
  write_velocity_figure(series, {4.5, 7.0}, o);
  const Image png = read_png(o.png_path);
  EXPECT_EQ(png.width, 1200);
  EXPECT_EQ(png.height, 800);
  std::ifstream svg(o.vector_path);
  std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("mpc_worst"), std::string::npos);
  if (const char* d = std::getenv("OCCNAV_RENDER_DUMP")) fs::copy_file(o.png_path, fs::path(d) / "fig4.png",
                                                                       fs::copy_options::overwrite_existing);
  o.vector_path = (dir / "fig4.eps").string();
  EXPECT_THROW(write_velocity_figure(series, {}, o), InputError);
}

// Runs argv (no shell) and returns its stdout; "" when it cannot run.
std::string capture(const std::vector<std::string>& argv) { return run_process(argv).out; }

// 25 steps of the demo episode, the robot moving 0.1 m a step.
EpisodeRecord demo_record(const Scenario& s) {
  EpisodeRecord rec;
  for (int i = 0; i < 25; ++i) {
    RecordedStep st = test::demo_step(s);
    st.t = 0.1 * i;
    st.pose.p.x = 3.0 + 0.1 * i;
    rec.steps.push_back(st);
  }
  return rec;
}

TEST(Render, VideoNeedsFfmpeg) {
  const Scenario s = test::demo_scenario();
  const EpisodeRecord rec = demo_record(s);
  const fs::path dir = temp_dir("video");
  VideoOptions o;
  o.path = (dir / "e.mp4").string();
  o.fps = 10.0;
  o.render.width = 160;
  o.render.height = 120;

  // Without ffmpeg on PATH: a clear message, nothing written.
  {
    const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", dir.c_str(), 1);
    try {
      write_episode_video(s, rec, o);
      ADD_FAILURE() << "expected RenderUnavailable";
    } catch (const RenderUnavailable& e) {
      EXPECT_NE(std::string(e.what()).find("ffmpeg is not on PATH"), std::string::npos);
    }
    setenv("PATH", saved.c_str(), 1);
    EXPECT_FALSE(fs::exists(o.path));
  }
  if (!program_on_path("ffmpeg") || !program_on_path("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not on PATH";
  REQUIRE_RENDERER(renderer);

  // 25 steps at 10 fps: 25 frames, 2.5 s, the frame size of the render options.
  const VideoInfo info = write_episode_video(s, rec, o);
  EXPECT_EQ(info.frames, 25);
  EXPECT_DOUBLE_EQ(info.duration_s, 2.5);
  const std::string probe =
      capture({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
               "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration", "-of", "default=nw=1", o.path});
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=120"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=25"), std::string::npos) << probe;
  const auto d = probe.find("duration=");
  ASSERT_NE(d, std::string::npos) << probe;
  EXPECT_NEAR(std::stod(probe.substr(d + 9)), 2.5, 0.05) << probe;
  // No temporary file left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".mp4";
  EXPECT_EQ(files, 1);

  // Every other step: 13 frames.
  o.every = 2;
  o.path = (dir / "half.mp4").string();
  EXPECT_EQ(write_episode_video(s, rec, o).frames, 13);

  // ffmpeg refusing the output (a folder that does not exist): InputError with its message, no file.
  o.path = (dir / "missing" / "e.mp4").string();
  EXPECT_THROW(write_episode_video(s, rec, o), InputError);
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

}  // namespace
}  // namespace occnav

namespace occnav {
namespace {

// Drawing cost depends on the image size, not on where the world lies (issue 15, item 4): a
// dashed line a trillion pixels long, and the whole snapshot zoomed in a million times or far
// from the origin, give about as many vertices as a normal view.
TEST(RenderBounds, DashedLinesAreClippedToTheImage) {
  DrawList near(100, 100, {255, 255, 255, 255}), far(100, 100, {255, 255, 255, 255});
  const Vec2 a[2] = {{-50.0, 50.0}, {150.0, 50.0}};
  const Vec2 b[2] = {{-1e12, 50.0}, {1e12, 50.0}};
  near.dashed_polyline(a, 2.0, {0, 0, 0, 255}, 6.0, 4.0);
  far.dashed_polyline(b, 2.0, {0, 0, 0, 255}, 6.0, 4.0);
  // 200 px at 10 px per dash period: about 20 dashes of two triangles each.
  EXPECT_GT(near.vertices().size(), 60u);
  EXPECT_LT(far.vertices().size(), 2 * near.vertices().size());
  EXPECT_GT(far.vertices().size(), 0u);
  // Entirely outside: nothing drawn; a non-finite point: nothing drawn.
  DrawList off(100, 100, {255, 255, 255, 255});
  const Vec2 c[2] = {{-1e12, 1e12}, {1e12, 1e12}};
  off.dashed_polyline(c, 2.0, {0, 0, 0, 255}, 6.0, 4.0);
  const Vec2 d[2] = {{0.0, 0.0}, {std::nan(""), 3.0}};
  off.dashed_polyline(d, 2.0, {0, 0, 0, 255}, 6.0, 4.0);
  EXPECT_EQ(off.vertices().size(), 0u);
}

TEST(RenderBounds, SnapshotCostDoesNotGrowWithZoomOrDistance) {
  const Scenario s = test::demo_scenario();
  const RecordedStep step = test::demo_step(s);
  RenderOptions o;
  o.width = 256;
  o.height = 256;
  o.view = ViewWindow{step.pose.p, 14.0};
  const std::size_t normal = compose_snapshot({s, step, {}}, o).vertices().size();
  // Zooming in 100 times more does not add vertices: the count is bounded by what is drawn
  // (circles at most 256 segments, dashes clipped to the image), not by the pixel lengths.
  o.view = ViewWindow{step.pose.p, 1e-3};
  const std::size_t zoomed = compose_snapshot({s, step, {}}, o).vertices().size();
  o.view = ViewWindow{step.pose.p, 1e-7};
  const std::size_t zoomed_more = compose_snapshot({s, step, {}}, o).vertices().size();
  o.view = ViewWindow{{1e9, -1e9}, 14.0};  // far from everything
  const std::size_t far = compose_snapshot({s, step, {}}, o).vertices().size();
  EXPECT_LE(zoomed_more, zoomed + zoomed / 10 + 100) << zoomed;
  EXPECT_LT(zoomed, 20 * normal) << normal;
  EXPECT_LE(far, normal + normal / 10 + 100) << normal;
}

}  // namespace
}  // namespace occnav

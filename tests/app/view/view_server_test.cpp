// The viewer's HTTP layer, in process, on a free loopback port: the token, the frames and their
// layout, colour modes, the 400s, files of the runs and nothing else, concurrent clients, saved
// pictures and movies, and a live world.

#include "app/view/view_server.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "../picture_commands_test.h"
#include "app/view/panel_source.h"
#include "render/colormap.h"
#include "render/pictures.h"
#include "render/png_io.h"
#include "sim/io/json.h"
#include "sim/io/scene_io.h"
#include "sim/world.h"

namespace rubble::app::view {
namespace {

namespace fs = std::filesystem;
using testing::PictureRun;

sim::Result<sim::Json> parse(const std::string& text) { return sim::parseJson(text, "reply"); }

class ViewServerTest : public PictureRun {
 protected:
  void SetUp() override {
    auto run = openRecordedRun(PictureRun::run);
    ASSERT_TRUE(run) << run.error().message;
    ViewConfig c;
    c.port = 0;
    c.outDir = (dir / ("out" + std::to_string(counter++))).string();
    out = c.outDir;
    auto s = ViewServer::create(c, {std::move(*run)});
    ASSERT_TRUE(s) << s.error().message;
    server = std::move(*s);
    server->start();
  }
  void TearDown() override { server->stop(); }

  httplib::Client client() const { return httplib::Client("127.0.0.1", server->port()); }
  std::string withToken(const std::string& path) const {
    return path + (path.find('?') == std::string::npos ? "?" : "&") + "token=" + server->token();
  }
  // A PNG from memory, through a file (png_io reads files).
  render::Image png(const std::string& bytes) const {
    static std::atomic<int> next{0};  // one file per call: clients decode concurrently
    const fs::path p = dir / ("decode_" + std::to_string(next++) + ".png");
    std::ofstream(p, std::ios::binary) << bytes;
    auto im = render::readPng(p.string());
    EXPECT_TRUE(im) << (im ? "" : im.error().message);
    return im ? *im : render::Image{};
  }
  // The raw answer to a request line sent as is (no client-side normalisation of the path).
  std::string raw(const std::string& target) const {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(server->port()));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return "";
    const std::string req = "GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
    if (::write(fd, req.data(), req.size()) < 0) return "";
    std::string reply;
    char buf[4096];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) reply.append(buf, n);
    ::close(fd);
    return reply;
  }

  std::unique_ptr<ViewServer> server;
  std::string out;
  static inline int counter = 0;
};

TEST_F(ViewServerTest, EveryRequestNeedsTheToken) {
  auto c = client();
  for (const char* path : {"/", "/viewer.js", "/api/info", "/api/frame?frame=0",
                           "/runs/0/series.csv", "/nonexistent"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path;
    EXPECT_NE(r->body.find("access token"), std::string::npos) << path;
    auto wrong =
        c.Get(std::string(path) + (std::string(path).find('?') == std::string::npos ? "?" : "&") +
              "token=" + std::string(32, '0'));
    EXPECT_EQ(wrong->status, 403) << path;
  }
  EXPECT_EQ(c.Post("/api/picture")->status, 403);
  // The token opens the page and sets a cookie that opens the rest.
  auto page = c.Get(withToken("/"));
  ASSERT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>rubble view</title>"), std::string::npos);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  const std::string cookie = page->get_header_value("Set-Cookie");
  ASSERT_NE(cookie.find("HttpOnly"), std::string::npos);
  const std::string pair = cookie.substr(0, cookie.find(';'));
  EXPECT_EQ(c.Get("/viewer.js", {{"Cookie", "other=1; " + pair}})->status, 200);
  EXPECT_EQ(c.Get("/viewer.js", {{"Cookie", "x" + pair}})->status, 403);  // another cookie's name
  EXPECT_EQ(c.Get("/api/info", {{"X-Rubble-Token", server->token()}})->status, 200);
  // A wrong header is refused even beside the right cookie; an empty one (a reloaded page) is no
  // claim, so the cookie decides.
  EXPECT_EQ(c.Get("/api/info", {{"X-Rubble-Token", std::string(32, '0')}, {"Cookie", pair}})
                ->status,
            403);
  EXPECT_EQ(c.Get("/api/info", {{"X-Rubble-Token", ""}, {"Cookie", pair}})->status, 200);
  EXPECT_EQ(c.Get("/api/info", {{"X-Rubble-Token", ""}})->status, 403);
}

TEST_F(ViewServerTest, FramesAreRenderedAtTheAskedSizeWithTheirLayout) {
  auto c = client();
  auto info = c.Get(withToken("/api/info"));
  ASSERT_EQ(info->status, 200);
  auto j = parse(info->body);
  ASSERT_TRUE(j);
  ASSERT_EQ((*j)["runs"].size(), 1u);
  EXPECT_EQ((*j)["growing"], false);
  EXPECT_EQ((*j)["runs"][0]["grains"], 100);
  EXPECT_EQ((*j)["runs"][0]["frames"].size(), 11u);  // period ends 0..3 and 7 during quake 1
  auto jpeg = c.Get(withToken("/api/frame?frame=3&w=320&h=200"));
  ASSERT_EQ(jpeg->status, 200) << jpeg->body;
  EXPECT_EQ(jpeg->get_header_value("Content-Type"), "image/jpeg");
  EXPECT_EQ(jpeg->body.substr(0, 3), "\xff\xd8\xff");  // a JPEG's start-of-image marker
  auto r = c.Get(withToken("/api/frame?frame=3&w=320&h=200&fmt=png"));
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  const render::Image im = png(r->body);
  EXPECT_EQ(im.width, 320);
  EXPECT_EQ(im.height, 200);
  auto layout = parse(r->get_header_value("X-Rubble-Layout"));
  ASSERT_TRUE(layout);
  EXPECT_EQ((*layout)["width"], 320);
  ASSERT_EQ((*layout)["panels"].size(), 1u);
  EXPECT_GT((*layout)["view"]["hw"].get<double>(), 1.0);
  // The same frame again comes from the cache.
  const auto before = server->framesRendered();
  ASSERT_EQ(c.Get(withToken("/api/frame?frame=3&w=320&h=200&fmt=png"))->body, r->body);
  EXPECT_EQ(server->framesRendered(), before);
}

TEST_F(ViewServerTest, BadParametersGet400WithAMessage) {
  auto c = client();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/api/frame?w=abc", "parameter w='abc'"},
      {"/api/frame?frame=11", "has frames 0..10"},
      {"/api/frame?color=rainbow", "parameter color='rainbow'"},
      {"/api/frame?cmap=jet", "parameter cmap='jet'"},
      {"/api/frame?runs=1", "parameter runs='1'"},
      {"/api/frame?frame=1&frame=2", "given more than once"},
      {"/api/frame?zoom=2", "unknown parameter 'zoom'"},
      {"/api/info?x=1", "unknown parameter 'x'"},
      {"/api/movie?from=3&to=1", "from must not come after to"},
      {"/api/frame?frame=0&color=displacement&since=99", "is not in"},
  };
  for (const auto& [path, says] : cases) {
    auto r = path.rfind("/api/movie", 0) == 0 ? c.Post(withToken(path)) : c.Get(withToken(path));
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 400) << path;
    auto j = parse(r->body);
    ASSERT_TRUE(j) << path << ": " << r->body;
    EXPECT_NE((*j)["error"].get<std::string>().find(says), std::string::npos)
        << path << ": " << r->body;
  }
  // A request line that is not HTTP at all.
  EXPECT_EQ(raw("/api/info?token=" + server->token() + " HTTP/1.1 junk").find("HTTP/1.1 200"),
            std::string::npos);
}

TEST_F(ViewServerTest, OnlyFilesOfTheRunsAreServed) {
  auto c = client();
  auto series = c.Get(withToken("/runs/0/series.csv"));
  ASSERT_EQ(series->status, 200);
  EXPECT_EQ(series->body.rfind("quake,", 0), 0u);
  // Outside the run: "..", encoded or not, a symbolic link, a directory, another run index.
  fs::create_symlink("/etc/passwd", fs::path(run) / "escape.txt");
  const std::string t = "token=" + server->token();
  for (const std::string& target :
       {"/runs/0/../../../../etc/passwd?" + t, "/runs/0/%2e%2e/%2e%2e/%2e%2e/etc/passwd?" + t,
        "/runs/0/..%2f..%2f..%2fetc%2fpasswd?" + t, "/runs/0/escape.txt?" + t,
        "/runs/0//etc/passwd?" + t, "/runs/0/./series.csv?" + t, "/runs/1/series.csv?" + t,
        "/download/../run/series.csv?" + t, "/download/%2e%2e%2frun%2fseries.csv?" + t}) {
    const std::string reply = raw(target);
    EXPECT_EQ(reply.find("root:"), std::string::npos) << target;
    EXPECT_EQ(reply.find("quake,"), std::string::npos) << target;
    EXPECT_TRUE(reply.rfind("HTTP/1.1 404", 0) == 0 || reply.rfind("HTTP/1.1 400", 0) == 0)
        << target << ": " << reply.substr(0, 60);
  }
  fs::remove(fs::path(run) / "escape.txt");
}

TEST_F(ViewServerTest, ConcurrentClientsGetTheirOwnFrames) {
  constexpr int kClients = 6, kEach = 8;
  std::atomic<int> ok{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < kClients; ++k)
    threads.emplace_back([&, k] {
      auto c = client();
      for (int i = 0; i < kEach; ++i) {
        const int w = 64 + 2 * k;  // each client its own size: no two share a cached frame
        auto r = c.Get(withToken("/api/frame?frame=" + std::to_string((k + i) % 11) +
                                 "&w=" + std::to_string(w) + "&h=48&fmt=png"));
        if (r && r->status == 200 && png(r->body).width == w) ++ok;
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok.load(), kClients * kEach);
}

TEST_F(ViewServerTest, ColourModesChangeThePicture) {
  auto c = client();
  // Where a large grain is (the test's own PanelMapping, from /api/grains), population mode
  // paints the colormap's t = 1 colour; size mode paints it by its radius.
  auto grains = c.Get(withToken("/api/grains?frame=3&w=400&h=400&bar=0&overlays=0"));
  ASSERT_EQ(grains->status, 200);
  auto g = parse(grains->body);
  ASSERT_TRUE(g);
  const auto& list = (*g)["frames"][0]["grains"];
  ASSERT_EQ(list.size(), 100u);
  auto cm = render::Colormap::load(render::kDefaultColormap, render::assetDir());
  ASSERT_TRUE(cm);
  const render::Rgba8 blue = render::toRgba8(cm->sample(1.0)),
                      red = render::toRgba8(cm->sample(0.0));
  auto pop =
      c.Get(withToken("/api/frame?frame=3&w=400&h=400&bar=0&overlays=0&color=population&fmt=png"));
  ASSERT_EQ(pop->status, 200);
  const render::Image im = png(pop->body);
  int large = 0, small = 0;
  for (const auto& grain : list) {
    const int x = static_cast<int>(grain[0].get<double>()),
              y = static_cast<int>(grain[1].get<double>());
    const render::Rgba8 p = im.at(x, y);
    const render::Rgba8 want = grain[3].get<int>() ? blue : red;
    if (std::abs(p.r - want.r) <= 2 && std::abs(p.g - want.g) <= 2 && std::abs(p.b - want.b) <= 2)
      ++(grain[3].get<int>() ? large : small);
  }
  EXPECT_EQ(large, 20);
  EXPECT_EQ(small, 80);
  auto size = c.Get(withToken("/api/frame?frame=3&w=400&h=400&bar=0&overlays=0"));
  EXPECT_NE(size->body, pop->body);
  // Speed needs two frames: recorded runs have them (differences), and say so in the bar.
  EXPECT_EQ(c.Get(withToken("/api/frame?frame=5&w=200&h=200&color=speed"))->status, 200);
  EXPECT_EQ(c.Get(withToken("/api/frame?frame=0&w=200&h=200&color=spin"))->status, 200);
  EXPECT_EQ(c.Get(withToken("/api/frame?frame=3&w=200&h=200&color=displacement&since=1"))->status,
            200);
}

TEST_F(ViewServerTest, SavedPicturesAndMoviesAreOfferedForDownload) {
  auto c = client();
  auto pic = c.Post(withToken("/api/picture?frame=2&w=640&h=360&color=population"));
  ASSERT_EQ(pic->status, 200) << pic->body;
  auto j = parse(pic->body);
  ASSERT_TRUE(j);
  const std::string file = (*j)["file"];
  EXPECT_TRUE(fs::exists(fs::path(out) / file));
  auto got = c.Get(withToken((*j)["url"].get<std::string>()));
  ASSERT_EQ(got->status, 200);
  EXPECT_NE(got->get_header_value("Content-Disposition").find(file), std::string::npos);
  const render::Image im = png(got->body);
  EXPECT_EQ(im.width, 640);
  EXPECT_EQ(im.height, 360);
  // What is shown, saved: the same query at the shown size gives the same pixels.
  auto shown = c.Get(withToken("/api/frame?frame=2&w=640&h=360&color=population&fmt=png"));
  EXPECT_EQ(png(shown->body).rgba, im.rgba);
  // A second save does not overwrite the first.
  auto again = c.Post(withToken("/api/picture?frame=2&w=640&h=360&color=population"));
  EXPECT_NE(parse(again->body).value()["file"], file);
  auto movie = c.Post(withToken("/api/movie?from=1&to=1&w=160&h=120"));
  ASSERT_EQ(movie->status, 200) << movie->body;
  auto m = parse(movie->body);
  EXPECT_EQ((*m)["frames"], 8);  // quake 1's seven slow-motion frames and its period end
  EXPECT_EQ((*m)["fps"], render::heldFrameRate(8));
  EXPECT_GT(fs::file_size(fs::path(out) / (*m)["file"].get<std::string>()), 1000u);
  EXPECT_EQ(c.Post(withToken("/api/movie?from=1&to=1&w=161&h=120"))->status, 400);
}

// Two runs side by side on one slider: it counts the frames of the run that has more (here the
// second, with slow motion), and the other shows its frame of the same instant or its nearest.
TEST_F(ViewServerTest, SideBySideRunsShareOneSliderLedByTheRunWithMoreFrames) {
  const std::string shorter = (dir / "short").string();
  const auto made = testing::rubble("run " + (dir / "tiny.toml").string() + " --quakes 1 --out " +
                                    shorter + " --force");
  ASSERT_EQ(made.code, 0) << made.output;
  auto a = openRecordedRun(shorter);
  auto b = openRecordedRun(run);
  ASSERT_TRUE(a && b);
  ViewConfig config;
  config.port = 0;
  config.outDir = out + "_two";
  auto made2 = ViewServer::create(config, {std::move(*a), std::move(*b)});
  ASSERT_TRUE(made2) << made2.error().message;
  ViewServer& two = **made2;
  two.start();
  httplib::Client c("127.0.0.1", two.port());
  const std::string t = "&token=" + two.token();
  auto info = parse(c.Get("/api/info?token=" + two.token())->body);
  ASSERT_TRUE(info);
  const sim::Json& longFrames = (*info)["runs"][1]["frames"];
  ASSERT_EQ((*info)["runs"][0]["frames"].size(), 2u);  // quakes 0 and 1
  ASSERT_EQ(longFrames.size(), 11u);
  // Without a lead the first run counts: its two frames only.
  auto beyond = c.Get("/api/frame?runs=0,1&frame=5&w=200&h=100" + t);
  EXPECT_EQ(beyond->status, 400);
  EXPECT_NE(beyond->body.find("short has frames 0..1"), std::string::npos) << beyond->body;
  // Led by the second run, every one of its frames can be shown, the first run beside it.
  for (std::size_t k = 0; k < longFrames.size(); ++k) {
    auto g = c.Get("/api/grains?runs=0,1&lead=1&frame=" + std::to_string(k) + "&w=400&h=200" + t);
    ASSERT_EQ(g->status, 200) << g->body;
    auto j = parse(g->body);
    ASSERT_TRUE(j);
    const sim::Json& shown = (*j)["frames"];
    EXPECT_EQ(shown[1]["quake"], longFrames[k][0]) << k;
    EXPECT_DOUBLE_EQ(shown[1]["time"].get<double>(), longFrames[k][1].get<double>()) << k;
    // The short run: its own quake 0 or 1, whichever is nearer in time.
    const double tShown = shown[0]["time"].get<double>(), tLead = longFrames[k][1].get<double>();
    for (const auto& f : (*info)["runs"][0]["frames"])
      EXPECT_LE(std::abs(tShown - tLead), std::abs(f[1].get<double>() - tLead) + 1e-9) << k;
  }
  // A frame the short run lacks is named in the note, in seconds a person reads.
  auto late = c.Get("/api/frame?runs=0,1&lead=1&frame=10&w=200&h=100" + t);
  ASSERT_EQ(late->status, 200);
  const std::string note = late->get_header_value("X-Rubble-Note");
  EXPECT_NE(note.find("short has no frame at t = "), std::string::npos) << note;
  EXPECT_EQ(note.find("000000"), std::string::npos) << note;
  // Force chains asked of a run that recorded no contacts: the note says so, for that run only.
  auto chains = c.Get("/api/frame?runs=0,1&lead=1&frame=10&w=200&h=100&chains=1" + t);
  ASSERT_EQ(chains->status, 200);
  const std::string chainNote = chains->get_header_value("X-Rubble-Note");
  EXPECT_NE(chainNote.find("short: no force chains"), std::string::npos) << chainNote;
  EXPECT_EQ(chainNote.find("run: no force chains"), std::string::npos) << chainNote;
  // The lead must be a run shown.
  EXPECT_EQ(c.Get("/api/frame?runs=0&lead=1" + t)->status, 400);
  EXPECT_EQ(c.Get("/api/frame?lead=2" + t)->status, 400);
  // A saved picture is named after both runs.
  auto pic = c.Post("/api/picture?runs=0,1&lead=1&frame=10&w=200&h=100" + t);
  ASSERT_EQ(pic->status, 200) << pic->body;
  EXPECT_EQ((*parse(pic->body))["file"].get<std::string>().rfind("short+run_quake3_size", 0), 0u)
      << pic->body;
  two.stop();
}

TEST(LiveFeed, ShowsAWorldWithItsExactVelocities) {
  auto scene = sim::parseScene(
      "name = \"tiny\"\n[grains]\nn_large = 5\nn_small = 20\n[quake]\nperiod = 1.0\nduration = "
      "0.1\n",
      "tiny.toml");
  ASSERT_TRUE(scene) << scene.error().message;
  auto world = sim::World::create(*scene);
  ASSERT_TRUE(world);
  auto feed = std::make_shared<LiveFeed>("live", "");
  EXPECT_EQ(feed->frames().size(), 0u);
  for (int k = 0; k < 300; ++k) (*world)->step();
  feed->publish(**world, nullptr);
  for (int k = 0; k < 300; ++k) (*world)->step();
  feed->publish(**world, nullptr);
  ASSERT_EQ(feed->frames().size(), 2u);
  EXPECT_GT(feed->version(), 0u);
  auto f = feed->frame(1);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->speed.size(), 25u);
  EXPECT_DOUBLE_EQ(f->speed[3], std::hypot((*world)->state().vx[3], (*world)->state().vy[3]));
  EXPECT_TRUE(f->before);
  EXPECT_FALSE(feed->frame(2));
  ViewConfig c;
  c.port = 0;
  auto s = ViewServer::create(c, {feed});
  ASSERT_TRUE(s);
  (*s)->start();
  httplib::Client client("127.0.0.1", (*s)->port());
  auto r = client.Get("/api/frame?frame=1&w=200&h=160&color=speed&token=" + (*s)->token());
  EXPECT_EQ(r->status, 200);
  // Its frames keep coming: the page is told to poll and follow them.
  auto info = parse(client.Get("/api/info?token=" + (*s)->token())->body);
  ASSERT_TRUE(info);
  EXPECT_EQ((*info)["growing"], true);
  EXPECT_EQ((*info)["live"], nullptr);  // but nothing for its live buttons to steer
  // Not a live run: the page's run/pause buttons are refused.
  EXPECT_EQ(client.Post("/api/live/run?token=" + (*s)->token())->status, 409);
  (*s)->stop();
}

}  // namespace
}  // namespace rubble::app::view

// `rubble plot` and `rubble report` through the real binary on tiny runs: the files they promise
// exist, are PNGs of the asked size, and bad input is refused with a message.

#include <gtest/gtest.h>

#include "cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

int rubble(const std::string& args, std::string* output = nullptr) {
  const rubble::testing::Ran r = rubble::testing::rubble(args);
  if (output) *output = r.output;
  return r.code;
}

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23), 0 if not a PNG.
std::pair<std::uint32_t, std::uint32_t> pngSize(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(sig, sig + 8, h)) return {0, 0};
  auto be = [&](int o) {
    return std::uint32_t(h[o]) << 24 | std::uint32_t(h[o + 1]) << 16 |
           std::uint32_t(h[o + 2]) << 8 | h[o + 3];
  };
  return {be(16), be(20)};
}

class PlotCommands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("rubble_plot_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "tiny.toml") << "[grains]\nn_large = 20\nn_small = 80\n"
                                        "[quake]\nperiod = 2.0\nduration = 0.2\n";
    for (const char* mu : {"0.3", "0.8"})
      ASSERT_EQ(
          rubble("run " + (dir / "tiny.toml").string() + " --quakes 6 --set contact.mu=" + mu +
                 " --set name=mu" + mu + " --out " + (dir / ("mu" + std::string(mu))).string()),
          0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  static fs::path dir;
};
fs::path PlotCommands::dir;

TEST_F(PlotCommands, PlotWritesAPngOfTheAskedSize) {
  const fs::path out = dir / "psi.png";
  std::string text;
  ASSERT_EQ(rubble("plot " + (dir / "mu0.3").string() + " " + (dir / "mu0.8").string() +
                       " --width 640 --height 480 --out " + out.string(),
                   &text),
            0)
      << text;
  EXPECT_EQ(pngSize(out), (std::pair<std::uint32_t, std::uint32_t>{640, 480}));
  EXPECT_NE(text.find("mu0.3"), std::string::npos);  // one line per run with its fit verdict
}

TEST_F(PlotCommands, PlotWritesSvgAndPdf) {
  ASSERT_EQ(rubble("plot " + (dir / "mu0.3").string() + " --out " + (dir / "psi.svg").string()), 0);
  ASSERT_EQ(rubble("plot " + (dir / "mu0.3").string() + " --out " + (dir / "psi.pdf").string()), 0);
  std::ifstream svg(dir / "psi.svg");
  std::stringstream s;
  s << svg.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  std::ifstream pdf(dir / "psi.pdf", std::ios::binary);
  char head[5] = {};
  pdf.read(head, 4);
  EXPECT_EQ(std::string(head), "%PDF");
}

TEST_F(PlotCommands, PlotRefusesBadInput) {
  std::string text;
  EXPECT_EQ(rubble("plot /no/such/run --out " + (dir / "x.png").string(), &text), 2);
  EXPECT_NE(text.find("/no/such/run"), std::string::npos) << text;
  EXPECT_EQ(
      rubble("plot " + (dir / "mu0.3").string() + " --out " + (dir / "x.gif").string(), &text), 1);
  EXPECT_NE(text.find("unknown extension"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "x.gif"));
}

TEST_F(PlotCommands, ReportChoosesFiguresFromWhatVaries) {
  const fs::path out = dir / "report";
  std::string text;
  ASSERT_EQ(rubble("report " + (dir / "mu0.3").string() + " " + (dir / "mu0.8").string() +
                       " --out " + out.string(),
                   &text),
            0)
      << text;
  EXPECT_GT(pngSize(out / "fig5_mobility_vs_mu.png").first, 0u);  // μ varies
  EXPECT_GT(pngSize(out / "fig8_sliding_vs_mu.png").first, 0u);
  EXPECT_FALSE(fs::exists(out / "fig4_strength.png"));    // T_S √g does not
  EXPECT_FALSE(fs::exists(out / "fig9_10_inertia.png"));  // nor J*
  std::ifstream md(out / "report.md");
  std::stringstream s;
  s << md.rdbuf();
  EXPECT_NE(s.str().find("| mu0.3 | 0.3 |"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("| mu0.8 | 0.8 |"), std::string::npos);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(PlotCommands, RefitRewritesTheAnalysisFromTheSeriesAndNothingElse) {
  // A summary whose analysis an "older rule" wrote (here: its fit verdicts replaced by a marker):
  // refit puts back what this build's analysis of series.csv says, the rest of the file as it was.
  const fs::path run = dir / "refit";
  fs::remove_all(run);
  fs::copy(dir / "mu0.8", run);
  const std::string original = slurp(run / "summary.json");
  std::string stale = original;
  for (std::size_t at = stale.find("\"analysis\"");
       (at = stale.find("\"status\": \"", at)) != std::string::npos; ++at)
    stale.replace(at + 11, stale.find('"', at + 11) - (at + 11), "old-rule");
  ASSERT_NE(stale, original);
  std::ofstream(run / "summary.json") << stale;
  std::string out;
  ASSERT_EQ(rubble("refit " + run.string(), &out), 0) << out;
  EXPECT_NE(out.find(run.string() + ": "), std::string::npos) << out;
  const std::string refitted = slurp(run / "summary.json");
  EXPECT_EQ(refitted.find("old-rule"), std::string::npos) << refitted;
  EXPECT_NE(refitted.find("\"analysis_by\""), std::string::npos);
  // Everything but the added record equals what the run itself wrote with this build.
  const std::size_t by = refitted.find(",\n  \"analysis_by\"");
  ASSERT_NE(by, std::string::npos);
  const std::size_t byEnd = refitted.find("\n  }", by) + 4;
  EXPECT_EQ(refitted.substr(0, by) + refitted.substr(byEnd), original);
}

TEST_F(PlotCommands, RefitRefusesWhatIsNotARunAndKeepsTheFile) {
  const fs::path run = dir / "refit_bad";
  fs::remove_all(run);
  fs::copy(dir / "mu0.3", run);
  const std::string summary = slurp(run / "summary.json");
  std::ofstream(run / "series.csv") << "quake,t,Psi\n1,oops\n";  // damaged series
  std::string out;
  EXPECT_EQ(rubble("refit " + run.string(), &out), 2) << out;
  EXPECT_NE(out.find("series.csv"), std::string::npos) << out;
  EXPECT_EQ(slurp(run / "summary.json"), summary);  // nothing written
  EXPECT_EQ(rubble("refit " + (dir / "nowhere").string(), &out), 2) << out;
  EXPECT_NE(out.find("nowhere/summary.json"), std::string::npos) << out;
  std::ofstream(run / "summary.json") << "{\"format\": \"something else\"}\n";
  EXPECT_EQ(rubble("refit " + run.string(), &out), 2) << out;
  EXPECT_NE(out.find("not a rubble summary"), std::string::npos) << out;
}

}  // namespace

#include "sim/io/scene_io.h"
#include "sim/io/toml_text.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rubble::sim {
namespace {

TEST(SceneIo, EmptyFileGivesPaperDefaults) {
  auto s = parseScene("", "<test>");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->grains.nLarge, 200);
  EXPECT_EQ(s->grains.nSmall, 800);
  EXPECT_EQ(s->contact.kn, 1e4);
  EXPECT_EQ(s->contact.gamma, 30.0);
  EXPECT_DOUBLE_EQ(s->kt(), 2e4 / 7.0);
  EXPECT_EQ(s->quake.period, 12.5);
  EXPECT_EQ(s->quake.duration, 1.25);
  EXPECT_EQ(s->dt, 5e-4);
  EXPECT_FALSE(s->contact.attractiveDashpot);
}

TEST(SceneIo, ReadsSectionsAndInfiniteInertia) {
  auto s =
      parseScene("name = \"x\"\n[contact]\nmu = 0.3\n[grains]\ninertia_scale = inf\n", "<test>");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->name, "x");
  EXPECT_EQ(s->contact.mu, 0.3);
  EXPECT_TRUE(std::isinf(s->grains.inertiaScale));
}

TEST(SceneIo, UnknownKeyIsNamedWithItsLine) {
  auto s = parseScene("[contact]\nmu = 0.5\nfriction = 0.3\n", "scene.toml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("scene.toml:3"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("unknown key 'contact.friction'"), std::string::npos);
  EXPECT_NE(s.error().message.find("contact.mu"), std::string::npos);  // lists the known keys
}

TEST(SceneIo, OutOfRangeNamesKeyValueAndRange) {
  auto s = parseScene("[contact]\nmu = -0.5\n", "scene.toml");
  ASSERT_FALSE(s);
  const std::string& m = s.error().message;
  EXPECT_NE(m.find("contact.mu"), std::string::npos) << m;
  EXPECT_NE(m.find("-0.5"), std::string::npos) << m;
  EXPECT_NE(m.find("[0.0, 100.0]"), std::string::npos) << m;
}

TEST(SceneIo, WrongTypeIsAnError) {
  auto s = parseScene("[grains]\nn_large = 2.5\n", "scene.toml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("must be an integer"), std::string::npos);
  auto b = parseScene("backend = \"bullet\"\n", "scene.toml");
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("soft|box2d"), std::string::npos) << b.error().message;
}

// Tables and values in the wrong places were once read as nothing: an unknown empty table, a
// key written as a table and an inline table for a number left the defaults in place silently.
TEST(SceneIo, MisplacedTablesAreNamedWithTheirLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c : {Case{"name = \"x\"\n[foo]\n", "scene.toml:2: unknown table [foo]"},
                        Case{"[contact.mu]\n", "scene.toml:1: contact.mu is a value"},
                        Case{"dt = {}\n", "scene.toml:1: dt is a value"},
                        Case{"[contact]\nmu = {}\n", "scene.toml:2: contact.mu is a value"},
                        Case{"[grains.n_large]\nx = 1\n", "grains.n_large is a value"},
                        Case{"[contact]\n[contact.extra]\n", "contact.extra"},
                        Case{"[grains]\nn_large = [1]\n", "must be an integer"},
                        Case{"[[quake]]\nperiod = 1.0\n", "quake"}}) {
    auto s = parseScene(c.text, "scene.toml");
    ASSERT_FALSE(s) << c.text;
    EXPECT_NE(s.error().message.find(c.message), std::string::npos)
        << c.text << "\n" << s.error().message;
  }
}

// Text on which the toml++ rubble links (3.3) reaches undefined behaviour (found by
// tests/fuzz/scene_fuzz.cpp; upstream marzer/tomlplusplus#294, #295, #301): refused first, with
// its line. Non-ASCII text inside strings and comments stays fine.
TEST(SceneIo, TextTomlMishandlesIsRefusedWithItsLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c :
       {Case{"name = \"x\"\n[.0, 100.0]\n", "scene.toml:2: not valid TOML: a table header"},
        Case{"[.a]\n", "scene.toml:1: not valid TOML: a table header"},
        Case{"[&\n", "scene.toml:1: not valid TOML: a table header"},
        Case{"[[[1]]]\n", "scene.toml:1: not valid TOML: a table header"},
        Case{"[[=\n", "scene.toml:1: not valid TOML: a table header"},
        Case{"\n\xcc\xaa\n", "scene.toml:2: not valid TOML: a character outside ASCII"},
        Case{"name = \"x\" \xef\xb8\x80\n", "scene.toml:1: not valid TOML: a character outside"}}) {
    auto s = parseScene(c.text, "scene.toml");
    ASSERT_FALSE(s) << c.text;
    EXPECT_NE(s.error().message.find(c.message), std::string::npos)
        << c.text << "\n" << s.error().message;
  }
  auto fine = parseScene(
      "# café\nname = \"naïve ☃\" # ünïcode\n[contact] # [.x]\nmu = 0.5\n"
      "[grains]\nn_large = 20\n",
      "scene.toml");
  ASSERT_TRUE(fine) << fine.error().message;
  EXPECT_EQ(fine->name, "naïve ☃");
  auto multi = parseScene("name = \"\"\"a\n[.b\n\xc3\xa9\"\"\"\n[quake]\nperiod = 2.0\n", "s");
  ASSERT_TRUE(multi) << multi.error().message;
  EXPECT_EQ(multi->quake.period, 2.0);
  // After a line-ending backslash (toml++ once mishandled a character outside ASCII there, #190).
  auto trimmed = parseScene("name = \"\"\"\\\n\xc2\xa7\"\"\"\n", "s");
  ASSERT_TRUE(trimmed) << trimmed.error().message;
  EXPECT_EQ(trimmed->name, "\xc2\xa7");
}

TEST(SceneIo, CrossFieldChecks) {
  EXPECT_FALSE(parseScene("[quake]\nduration = 13.0\n", "s"));
  EXPECT_FALSE(parseScene("[grains]\nlarge_min = 1.5\n", "s"));
  EXPECT_FALSE(parseScene("[grains]\nn_large = 0\nn_small = 0\n", "s"));
}

TEST(SceneIo, InvalidTomlReportsLine) {
  auto s = parseScene("[contact\nmu = 1\n", "bad.toml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("bad.toml:1"), std::string::npos) << s.error().message;
}

TEST(SceneIo, FormattedSceneReadsBackIdentically) {
  SceneDef a;
  a.name = "quote\"d";
  a.contact.mu = 0.123456789012345;
  a.grains.inertiaScale = INFINITY;
  a.field.rAst = 0.0;  // auto
  a.init.seed = 1234567890123ULL;
  a.box2d.dt = 1.0 / 60.0;
  const std::string text = formatScene(a);
  auto b = parseScene(text, "<formatted>");
  ASSERT_TRUE(b) << b.error().message << "\n" << text;
  EXPECT_EQ(formatScene(*b), text);
  EXPECT_EQ(b->contact.mu, a.contact.mu);
  EXPECT_EQ(b->box2d.dt, a.box2d.dt);
  EXPECT_EQ(b->name, a.name);
  EXPECT_EQ(b->init.seed, a.init.seed);
  EXPECT_NE(text.find("r_ast = \"auto\""), std::string::npos);
}

TEST(SceneIo, EveryKeyIsWrittenOut) {
  const std::string text = formatScene(SceneDef{});
  for (const std::string& key : sceneKeys()) {
    const std::string leaf = key.substr(key.find('.') == std::string::npos ? 0 : key.find('.') + 1);
    EXPECT_NE(text.find("\n" + leaf + " = "), std::string::npos) << key;
  }
}

TEST(SceneIo, OverridesApplyAndValidate) {
  SceneDef s;
  ASSERT_TRUE(applyOverride(s, "contact.mu=0.5"));
  EXPECT_EQ(s.contact.mu, 0.5);
  ASSERT_TRUE(applyOverride(s, "backend=box2d"));
  EXPECT_EQ(s.backend, "box2d");
  ASSERT_TRUE(applyOverride(s, "grains.inertia_scale=inf"));
  EXPECT_TRUE(std::isinf(s.grains.inertiaScale));
  auto bad = applyOverride(s, "contact.mu=-1");
  ASSERT_FALSE(bad);
  EXPECT_EQ(s.contact.mu, 0.5);  // unchanged on error
  EXPECT_FALSE(applyOverride(s, "contact.nope=1"));
  EXPECT_FALSE(applyOverride(s, "novalue"));
  EXPECT_FALSE(applyOverride(s, "quake.duration=20"));  // longer than the period
}

TEST(SceneIo, PresetsParse) {
  for (const char* name : {"reference", "realistic_rotation"}) {
    auto s = loadScene(std::string(RUBBLE_SOURCE_DIR) + "/assets/scenes/" + name + ".toml");
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->name, name);
  }
  auto ref = loadScene(std::string(RUBBLE_SOURCE_DIR) + "/assets/scenes/reference.toml");
  EXPECT_EQ(ref->contact.mu, 0.8);
  EXPECT_EQ(ref->grains.inertiaScale, 1e4);
  EXPECT_EQ(ref->quake.duration, 1.25);
  EXPECT_EQ(ref->field.g, 1.0);
}

TEST(SceneIo, MissingFileIsAnError) {
  auto s = loadScene("/nonexistent/scene.toml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("/nonexistent/scene.toml"), std::string::npos);
}

// Found by the scene fuzzer: a NUL before a BOM in a literal string took toml++ 3.3 to undefined
// behaviour. TOML allows no control character but tab, so the screen refuses them with the line.
TEST(SceneIo, ControlCharactersAreRefusedWithTheirLine) {
  const char text[] = "name = \"x\"\nmu = 1\0 'z\xef\xbb\xbf'\n";
  const std::string nul(text, sizeof text - 1);
  auto s = parseScene(nul, "<test>");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("<test>:2: not valid TOML: a control character (byte 0x00)"),
            std::string::npos)
      << s.error().message;
  EXPECT_TRUE(parseScene("name = \"x\"\t# a tab is allowed\r\n", "<test>"));
}

// Found by the scene fuzzer in CI: a string glued to a value (`+am"…"`, `1"…"`) sends toml++ 3.3's
// number scanner over the bytes outside ASCII inside it, and an unknown escape outside ASCII its
// error message, to undefined behaviour. TOML opens a string only where a key or value starts and
// has eight escapes, so the screen refuses the others, naming the line.
TEST(SceneIo, GluedStringsAndUnknownEscapesAreRefusedWithTheirLine) {
  auto s = parseScene("name = \"x\"\nmu = 1\"\xef\xbb\xb7t\"\n", "<test>");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("<test>:2: not valid TOML: a string right after '1'"),
            std::string::npos)
      << s.error().message;
  auto e = parseScene("name = \"\"\"a\\\xef\xbb\xb7\"\"\"\n", "<test>");  // fuzzer, CI
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("<test>:1: not valid TOML: an unknown escape"),
            std::string::npos)
      << e.error().message;
  EXPECT_TRUE(asciiToml(  // every TOML escape, and a line-ending backslash
      "a = \"\\b\\t\\n\\f\\r\\\"\\\\\\u00e9\\U0001F600\"\nb = \"\"\"x\\  \n  y\"\"\"\n", "<t>"));
  // Strings where TOML allows them: after a line start, blank, '=', '[', ',', '.' and '{'.
  EXPECT_TRUE(asciiToml("\"a\" = 1\nb.\"c\" = [\"d\",'e']\nf = {\"g\"=\"h\"}\n", "<test>"));
}

}  // namespace
}  // namespace rubble::sim


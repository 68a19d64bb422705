// The viewer's request parameters: defaults, every check, and the messages a 400 carries.

#include "app/view/view_query.h"

#include <gtest/gtest.h>

#include "app/view/access_token.h"
#include "app/view/served_files.h"

namespace rubble::app::view {
namespace {

const QueryLimits kLimits{2, {"grey", "redblue"}, 4096};

sim::Result<FrameQuery> parse(std::initializer_list<std::pair<const char*, const char*>> kv) {
  QueryParams p;
  for (const auto& [k, v] : kv) p.emplace(k, v);
  return parseFrameQuery(p, kLimits);
}

std::string messageOf(std::initializer_list<std::pair<const char*, const char*>> kv) {
  auto q = parse(kv);
  return q ? "(accepted)" : q.error().message;
}

TEST(ViewQuery, DefaultsAndAFullRequest) {
  auto d = parse({});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->frame, 0u);
  EXPECT_TRUE(d->runs.empty());
  EXPECT_EQ(d->color, render::ColorBy::Size);
  EXPECT_FALSE(d->view);
  auto q = parse({{"frame", "12"},
                  {"runs", "1,0"},
                  {"w", "640"},
                  {"h", "480"},
                  {"cx", "-1.5"},
                  {"cy", "2"},
                  {"hw", "10"},
                  {"color", "displacement"},
                  {"since", "3"},
                  {"cmap", "grey"},
                  {"marks", "1"},
                  {"chains", "true"},
                  {"overlays", "0"},
                  {"bar", "off"},
                  {"token", "ignored here"}});
  ASSERT_TRUE(q) << q.error().message;
  EXPECT_EQ(q->frame, 12u);
  EXPECT_EQ(q->runs, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(q->width, 640);
  EXPECT_DOUBLE_EQ(q->view->cx, -1.5);
  EXPECT_DOUBLE_EQ(q->view->halfWidth, 10.0);
  EXPECT_EQ(q->color, render::ColorBy::Displacement);
  EXPECT_EQ(q->since, 3);
  EXPECT_EQ(q->colormap, "grey");
  EXPECT_TRUE(q->marks && q->chains && !q->overlays && !q->colorBar);
}

TEST(ViewQuery, EveryMistakeIsNamed) {
  EXPECT_EQ(messageOf({{"w", "abc"}}),
            "parameter w='abc': expected a whole number from 16 to 4096");
  EXPECT_EQ(messageOf({{"w", "5000"}}),
            "parameter w='5000': expected a whole number from 16 to 4096");
  EXPECT_EQ(messageOf({{"frame", "-1"}}).rfind("parameter frame='-1'", 0), 0u);
  EXPECT_EQ(messageOf({{"runs", "0,2"}}),
            "parameter runs='0,2': expected run indices 0..1 separated by commas");
  EXPECT_EQ(messageOf({{"runs", ""}}).rfind("parameter runs=''", 0), 0u);
  EXPECT_EQ(messageOf({{"lead", "2"}}),
            "parameter lead='2': expected a whole number from 0 to 1");
  EXPECT_EQ(messageOf({{"runs", "0"}, {"lead", "1"}}),
            "parameter lead='1': expected one of the runs shown (runs=0)");
  EXPECT_EQ(messageOf({{"color", "rainbow"}}),
            "parameter color='rainbow': expected size, speed, spin, displacement or population");
  EXPECT_EQ(messageOf({{"cmap", "jet"}}), "parameter cmap='jet': expected one of grey, redblue");
  EXPECT_EQ(messageOf({{"marks", "yes"}}), "parameter marks='yes': expected 1 or 0");
  EXPECT_EQ(messageOf({{"fmt", "gif"}}), "parameter fmt='gif': expected jpeg or png");
  EXPECT_EQ(messageOf({{"cx", "1"}}), "parameters cx, cy and hw go together (a window)");
  EXPECT_EQ(messageOf({{"cx", "1"}, {"cy", "nan"}, {"hw", "3"}}).rfind("parameter cy='nan'", 0),
            0u);
  EXPECT_EQ(messageOf({{"cx", "0"}, {"cy", "0"}, {"hw", "0"}}).rfind("parameter hw='0'", 0), 0u);
  EXPECT_EQ(messageOf({{"frames", "1"}}).rfind("unknown parameter 'frames' (known: frame,", 0), 0u);
  QueryParams twice{{"w", "100"}, {"w", "200"}};
  auto t = parseFrameQuery(twice, kLimits);
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().message, "parameter w is given more than once");
}

TEST(ViewQuery, Movies) {
  QueryParams p{{"from", "2"}, {"to", "5"}, {"every", "2"}, {"w", "320"}, {"h", "240"}};
  auto m = parseMovieQuery(p, kLimits);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->from, 2);
  EXPECT_EQ(m->to, 5);
  EXPECT_EQ(m->every, 2);
  EXPECT_FALSE(m->fps);
  EXPECT_EQ(m->look.width, 320);
  QueryParams backwards{{"from", "5"}, {"to", "2"}};
  EXPECT_FALSE(parseMovieQuery(backwards, kLimits));
  QueryParams missing{{"from", "1"}};
  auto e = parseMovieQuery(missing, kLimits);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message, "parameter to is required (a quake)");
  // A frame request does not take the movie's parameters.
  QueryParams f{{"from", "1"}};
  EXPECT_FALSE(parseFrameQuery(f, kLimits));
}

TEST(AccessToken, RandomHexAndAnExactMatch) {
  const std::string a = newAccessToken(), b = newAccessToken();
  EXPECT_EQ(a.size(), 32u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(a, b);
  EXPECT_TRUE(tokenMatches(a, a));
  EXPECT_FALSE(tokenMatches(b, a));
  EXPECT_FALSE(tokenMatches(a.substr(0, 31), a));
  EXPECT_FALSE(tokenMatches(a + "0", a));
  EXPECT_FALSE(tokenMatches("", ""));  // an empty token never opens anything
}

}  // namespace
}  // namespace rubble::app::view

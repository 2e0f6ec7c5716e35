// Tests of Progress with a fake clock: rate limits, line format, quiet mode.
#include "io/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <sstream>

namespace grangas {
namespace {

struct Fake {
  std::ostringstream out;
  std::shared_ptr<double> now = std::make_shared<double>(100.0);
  Progress::Sink sink(bool terminal, int width = 80) {
    Progress::Sink s;
    s.out = &out;
    s.terminal = terminal;
    s.width = width;
    s.now_s = [t = now] { return *t; };
    return s;
  }
  size_t count(std::string_view what) const {
    const std::string text = out.str();
    size_t n = 0;
    for (size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) {
      ++n;
    }
    return n;
  }
};

TEST(Progress, PlainLinesOnlyEveryInterval) {
  Fake f;
  Progress p("equilibrate", 1000, 5.0, false, f.sink(false));
  *f.now += 1;
  p.update(100);
  *f.now += 3;
  p.update(400);
  EXPECT_EQ(f.out.str(), "");
  *f.now += 1;  // 5 s after the start
  p.update(500, "T = 1.002");
  EXPECT_EQ(f.count("\n"), 1u);
  EXPECT_NE(f.out.str().find("equilibrate: 50.0% (500/1000)"), std::string::npos) << f.out.str();
  EXPECT_NE(f.out.str().find("100/s"), std::string::npos) << f.out.str();
  EXPECT_NE(f.out.str().find("ETA 5s"), std::string::npos) << f.out.str();
  EXPECT_NE(f.out.str().find("T = 1.002"), std::string::npos);
  EXPECT_EQ(f.out.str().find('\r'), std::string::npos);
  *f.now += 2;
  p.update(700);
  EXPECT_EQ(f.count("\n"), 1u);
  p.finish();
  EXPECT_EQ(f.count("\n"), 2u);
  EXPECT_NE(f.out.str().find("equilibrate: done in 7s"), std::string::npos) << f.out.str();
  p.update(800);
  p.finish();
  EXPECT_EQ(f.count("\n"), 2u);
}

TEST(Progress, TerminalRedrawsAtMostFiveTimesPerSecond) {
  Fake f;
  Progress p("measure", 50, 5.0, false, f.sink(true));
  for (int i = 1; i <= 100; ++i) {  // 100 updates over 1 s
    *f.now += 0.01;
    p.update(i * 0.1);
  }
  EXPECT_GE(f.count("\r"), 4u);
  EXPECT_LE(f.count("\r"), 5u);
  EXPECT_EQ(f.count("\n"), 0u);  // redrawn in place
  EXPECT_NE(f.out.str().find('%'), std::string::npos);
  EXPECT_NE(f.out.str().find("ETA"), std::string::npos);
  p.finish();
  EXPECT_EQ(f.count("\n"), 1u);
  EXPECT_NE(f.out.str().find("100.0%"), std::string::npos);
}

TEST(Progress, TerminalLineFitsTheWidth) {
  Fake f;
  Progress p("a-rather-long-label", 10, 1.0, false, f.sink(true, 40));
  *f.now += 1;
  p.update(5, std::string(200, 'x'));
  const std::string text = f.out.str();
  const size_t start = text.rfind('\r') + 1;
  const size_t end = text.find("\x1b[K", start);
  EXPECT_LE(end - start, 39u);
}

TEST(Progress, QuietPrintsNothing) {
  Fake f;
  {
    Progress p("x", 10, 0.1, true, f.sink(true));
    for (int i = 0; i < 10; ++i) {
      *f.now += 1;
      p.update(i);
    }
    p.finish();
  }
  EXPECT_EQ(f.out.str(), "");
}

TEST(Progress, DestructorEndsAnOpenTerminalLine) {
  Fake f;
  {
    Progress p("x", 10, 1.0, false, f.sink(true));
    *f.now += 1;
    p.update(3);
  }
  EXPECT_EQ(f.out.str().back(), '\n');
}

TEST(Progress, FormatDuration) {
  EXPECT_EQ(format_duration(0), "0s");
  EXPECT_EQ(format_duration(59.4), "59s");
  EXPECT_EQ(format_duration(187), "3m07s");
  EXPECT_EQ(format_duration(7500), "2h05m");
  EXPECT_EQ(format_duration(-1), "?");
}

}  // namespace
}  // namespace grangas

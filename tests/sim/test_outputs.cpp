// What ismc simulate writes: the time series CSV (streamed in blocks) and the buffers it is kept in
// (core/util/large_pages.hpp, core/util/arena.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/sim/outputs.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/arena.hpp"
#include "core/util/g10.hpp"
#include "core/util/large_pages.hpp"

namespace ismc {
namespace {

// printf's %.10g: written by another implementation than the std::to_chars the CSV uses.
std::string printf_g10(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// A value of every kind the CSV meets: signed, tiny, huge, zero, exact integers, negative zero.
double any_value(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  switch (kind(rng)) {
    case 0:
      return 0.0;
    case 1:
      return -0.0;
    case 2:
      return std::round(u(rng) * 1e4);
    case 3:
      return u(rng) * std::pow(10.0, exponent(rng));
    default:
      return u(rng) * 2000.0;
  }
}

// 3,000 rows are about 1.5 MB, many of the writer's 64 KB blocks: a row lost, doubled or cut at a
// block boundary shows as a line that is not printf's.
TEST(TimeSeriesCsv, EveryRowAcrossTheWritersBlocksIsWhatPrintfWrites) {
  std::mt19937_64 rng(20261222);
  TimeSeries ts;
  const int rows = 3000;
  ts.reserve(rows);
  for (int r = 0; r < rows; ++r) {
    ts.t.push_back(1e-3 * r);
    for (auto* c : {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1}) {
      Vec6 v;
      for (int i = 0; i < 6; ++i) v[i] = any_value(rng);
      c->push_back(v);
    }
  }
  std::ostringstream out;
  write_timeseries_csv(out, ts);
  EXPECT_EQ(out.str(), timeseries_csv(ts));
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("t,Xd_x,Xd_y,Xd_z,Xd_alpha,Xd_beta,Xd_gamma,X_x,", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - 10), ",u1_5,u1_6") << line;
  int r = 0;
  for (; std::getline(in, line); ++r) {
    ASSERT_LT(r, rows) << "more rows than the series has";
    std::string expected = printf_g10(ts.t[r]);
    for (const auto* c : {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1})
      for (int i = 0; i < 6; ++i) expected += "," + printf_g10((*c)[r][i]);
    ASSERT_EQ(line, expected) << "row " << r;
  }
  EXPECT_EQ(r, rows);
}

// write_g10 against printf on 2 million values: random bit patterns (every exponent, NaN,
// infinities, subnormals), values of every decade, decimals of 10 digits plus or minus half a
// unit of the tenth (the rounding ties the fast path must hand over), the edges of its range, and
// values that round up into the next decade (9.9999999996 is "10").
TEST(WriteG10, EveryValueIsWrittenAsPrintfWritesIt) {
  std::mt19937_64 rng(1022);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> decade(-40, 40);
  std::vector<double> values = {1e-5,
                                std::nextafter(1e-5, 0.0),
                                1e15,
                                std::nextafter(1e15, 0.0),
                                1e10,
                                9999999999.5,
                                9999999999.4,
                                999999999.95,
                                0.5e-4,
                                9.9999999995e-5,
                                1.0,
                                -1.0,
                                5e-324,
                                1.7976931348623157e308,
                                0.1,
                                123456789012.0,
                                9.9999999996,
                                -9999999999.7,
                                9.99999999997e-5,
                                99999.9999996e7};
  for (int i = 0; i < 2000000; ++i) {
    double x = 0.0;
    switch (i % 4) {
      case 0: {
        const std::uint64_t b = bits(rng);
        std::memcpy(&x, &b, sizeof x);
        break;
      }
      case 1:
        x = u(rng) * std::pow(10.0, decade(rng));
        break;
      case 2: {
        const double scale = std::pow(10.0, decade(rng) % 8);
        x = (std::round(u(rng) * 1e10) / 1e10 + (u(rng) > 0 ? 0.5e-10 : -0.5e-10)) * scale;
        break;
      }
      default:
        x = std::round(u(rng) * 1e11) * 0.5 * std::pow(10.0, decade(rng) % 6 - 10);
    }
    values.push_back(x);
  }
  int wrong = 0;
  for (const double x : values) {
    char buf[40];
    const std::string ours(buf, write_g10(buf, x));
    if (ours != printf_g10(x) && ++wrong <= 10)
      ADD_FAILURE() << std::hexfloat << x << ": printf writes " << printf_g10(x) << ", write_g10 "
                    << ours;
  }
  EXPECT_EQ(wrong, 0);
}

// The smaps entry of the mapping that holds p ("" if none).
std::string smaps_entry(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::string line, entry;
  bool inside = false;
  while (std::getline(smaps, line)) {
    unsigned long lo = 0, hi = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx ", &lo, &hi) == 2 && line.find(':') > line.find('-')) {
      if (inside) return entry;
      inside = lo <= address && address < hi;
      entry.clear();
    }
    if (inside) entry += line + "\n";
  }
  return inside ? entry : "";
}

// The value of a field of an smaps entry ("" if it has none).
std::string smaps_field(const std::string& entry, const std::string& field) {
  std::istringstream in(entry);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) {
      const auto v = line.find_first_not_of(' ', field.size() + 1);
      return v == std::string::npos ? "" : line.substr(v);
    }
  return "";
}

// The buffer is aligned on a huge page, keeps what is written into it, and its mapping was asked
// for huge pages: the kernel's own smaps says so (VmFlags "hg", set by MADV_HUGEPAGE) wherever the
// kernel offers them ([madvise] or [always]). Whether it grants them (THPeligible, AnonHugePages)
// is the machine's business, recorded, not asserted.
TEST(LargePageAllocator, ALargeBufferIsOnAHugePageBoundaryAndAskedForHugePages) {
  std::vector<double, LargePageAllocator<double>> v(std::size_t{3} << 20);  // 24 MB
  ASSERT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % LargePageAllocator<double>::kPage, 0u);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i);
  v.push_back(-1.0);  // grows into a second buffer, copying the first
  EXPECT_EQ(v[12345], 12345.0);
  EXPECT_EQ(v.back(), -1.0);
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(thp, mode);
  if (mode.find("[never]") != std::string::npos || mode.empty())
    GTEST_SKIP() << "this kernel offers no transparent huge pages ('" << mode << "')";
  const std::string entry = smaps_entry(v.data());
  ASSERT_FALSE(entry.empty()) << "no mapping holds the buffer";
  EXPECT_NE((" " + smaps_field(entry, "VmFlags") + " ").find(" hg "), std::string::npos) << entry;
  RecordProperty("THPeligible", smaps_field(entry, "THPeligible"));
  RecordProperty("AnonHugePages", smaps_field(entry, "AnonHugePages"));
}

TEST(LargePageAllocator, ASmallBufferIsAnOrdinaryAllocation) {
  std::vector<double, LargePageAllocator<double>> v(1000, 2.5);
  v.resize(20000, 3.5);  // still below the threshold
  EXPECT_EQ(v[999], 2.5);
  EXPECT_EQ(v[19999], 3.5);
  EXPECT_LT(v.size() * sizeof(double), LargePageAllocator<double>::kThreshold);
}

// An arena hands out aligned, disjoint pieces in order and refuses what does not fit.
TEST(Arena, PiecesAreAlignedDisjointAndRefusedWhenFull) {
  Arena a(1000);
  auto* p = static_cast<char*>(a.take(10, 1));
  auto* q = static_cast<char*>(a.take(100, 64));
  ASSERT_NE(p, nullptr);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(q) % 64, 0u);
  EXPECT_GE(q, p + 10);
  EXPECT_TRUE(a.owns(p) && a.owns(q + 99));
  int outside = 0;
  EXPECT_FALSE(a.owns(&outside));
  EXPECT_EQ(a.take(1000, 1), nullptr);  // more than is left
  EXPECT_NE(a.take(800, 8), nullptr);   // what is left
  EXPECT_EQ(a.take(200, 8), nullptr);
}

// A reserved series puts its eight signals in one arena: the rows of each signal lie in it, the
// signals do not overlap, a move keeps the memory, a copy and growth past the reserve allocate
// elsewhere, and every value survives.
TEST(TimeSeries, AReservedSeriesKeepsItsSignalsInOneArena) {
  const std::size_t rows = 10001;  // the paper run's log
  TimeSeries ts;
  ts.reserve(rows);
  const std::shared_ptr<Arena> arena = ts.t.get_allocator().arena();
  ASSERT_NE(arena, nullptr);
  TimeSeries::Signal* signals[] = {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1};
  for (std::size_t r = 0; r < rows; ++r) {
    ts.t.push_back(static_cast<double>(r));
    for (int c = 0; c < 7; ++c) signals[c]->push_back(Vec6::Constant(r * 10.0 + c));
  }
  std::vector<std::pair<const char*, const char*>> spans;
  spans.emplace_back(reinterpret_cast<const char*>(ts.t.data()),
                     reinterpret_cast<const char*>(ts.t.data() + rows));
  for (const auto* v : signals) {
    EXPECT_EQ(v->get_allocator().arena(), arena);
    spans.emplace_back(reinterpret_cast<const char*>(v->data()),
                       reinterpret_cast<const char*>(v->data() + rows));
  }
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_TRUE(arena->owns(spans[i].first) && arena->owns(spans[i].second - 1)) << i;
    for (std::size_t j = i + 1; j < spans.size(); ++j)
      EXPECT_TRUE(spans[i].second <= spans[j].first || spans[j].second <= spans[i].first)
          << i << " and " << j << " overlap";
  }
  const Vec6* x = ts.X.data();
  TimeSeries moved;
  moved = std::move(ts);
  EXPECT_EQ(moved.X.data(), x);  // the memory moved with the allocator
  const TimeSeries copy = moved;
  EXPECT_EQ(copy.X.get_allocator().arena(), nullptr);
  EXPECT_FALSE(arena->owns(copy.X.data()));
  moved.X.push_back(Vec6::Constant(-1.0));  // past the reserve: the arena is full
  EXPECT_FALSE(arena->owns(moved.X.data()));
  for (std::size_t r = 0; r < rows; r += 997) {
    EXPECT_EQ(moved.t[r], static_cast<double>(r));
    EXPECT_EQ(moved.X[r][5], r * 10.0 + 1);
    EXPECT_EQ(copy.u1[r][0], r * 10.0 + 6);
  }
  EXPECT_EQ(moved.X.back()[0], -1.0);
}

}  // namespace
}  // namespace ismc

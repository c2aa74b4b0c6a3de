#include "blast/io/RestartFile.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

using blast::io::RestartReader;
using blast::io::RestartWriter;

namespace {
struct Pair {
  int index = 0;
  double value = 0.0;
};

std::string temporary(const char *name) {
  return (std::filesystem::temp_directory_path() / name).string();
}
} // namespace

TEST_CASE("Restart files give back every entry bit for bit", "[io][restart]") {
  const auto path = temporary("blast_restart_roundtrip.nc");
  // Values whose bits a text round trip would lose: a subnormal, -0, the largest double, 1/3.
  const std::vector<double> reals{0.1, -0.0, std::numeric_limits<double>::denorm_min(),
                                  std::numeric_limits<double>::max(), 1.0 / 3.0};
  const std::vector<std::array<int, 3>> triangles{{0, 1, 2}, {2, 1, 3}};
  const std::vector<std::vector<int>> lists{{1, 2}, {}, {3}};
  {
    RestartWriter writer;
    writer.put("reals", reals);
    writer.put("one", 2.5);
    writer.putInteger("steps", 1234567890123);
    writer.putText("name", "borehole\tcrack\n");
    writer.putRecords("triangles", triangles);
    writer.putRecords("pairs", std::vector<Pair>{{7, 0.7}});
    writer.putRecords("empty", std::vector<double>{});
    writer.putNested("lists", lists);
    writer.commit(path);
  }
  const RestartReader reader(path);
  const auto back = reader.reals("reals");
  REQUIRE(back.size() == reals.size());
  CHECK(std::memcmp(back.data(), reals.data(), reals.size() * sizeof(double)) == 0);
  CHECK(std::signbit(back[1]));
  CHECK(reader.real("one") == 2.5);
  CHECK(reader.integer("steps") == 1234567890123);
  CHECK(reader.text("name") == "borehole\tcrack\n");
  CHECK(reader.records<std::array<int, 3>>("triangles") == triangles);
  const auto pairs = reader.records<Pair>("pairs");
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].index == 7);
  CHECK(pairs[0].value == 0.7);
  CHECK(reader.records<double>("empty").empty());
  CHECK(reader.nested<int>("lists") == lists);
  CHECK_FALSE(reader.has("missing"));
  std::filesystem::remove(path);
}

TEST_CASE("Restart files refuse entries that are missing, of another type or of another record size",
          "[io][restart]") {
  const auto path = temporary("blast_restart_refuse.nc");
  RestartWriter writer;
  writer.put("reals", std::vector<double>{1.0, 2.0});
  writer.putRecords("pairs", std::vector<Pair>{{1, 1.0}});
  writer.commit(path);
  const RestartReader reader(path);
  CHECK_THROWS_AS(reader.reals("missing"), blast::InputError);
  CHECK_THROWS_WITH(reader.integers("reals"), Catch::Contains("'reals'") && Catch::Contains("another type"));
  using Triple = std::array<double, 3>;
  CHECK_THROWS_WITH(reader.records<Triple>("pairs"), Catch::Contains("16 bytes"));
  CHECK_THROWS_WITH(reader.real("reals"), Catch::Contains("holds 2 values"));
  std::filesystem::remove(path);
}

TEST_CASE("A restart file is replaced by the next commit, through a temporary that does not stay",
          "[io][restart]") {
  const auto path = temporary("blast_restart_atomic.nc");
  {
    RestartWriter first;
    first.put("time", 1.0);
    first.commit(path);
  }
  // An entry named twice is refused when put, before anything is written.
  RestartWriter second;
  second.put("time", 2.0);
  CHECK_THROWS_AS(second.put("time", 3.0), blast::Error);
  second.commit(path);
  CHECK(RestartReader(path).real("time") == 2.0);
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ofstream(temporary("blast_restart_garbage.nc")) << "not netCDF";
  CHECK_THROWS_WITH(RestartReader(temporary("blast_restart_garbage.nc")),
                    Catch::Contains("not a blastfdem restart file"));
  std::filesystem::remove(path);
  std::filesystem::remove(temporary("blast_restart_garbage.nc"));
}

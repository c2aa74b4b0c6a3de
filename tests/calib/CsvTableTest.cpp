#include "blast/calib/CsvTable.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>

using blast::calib::CsvTable;

TEST_CASE("CSV header names carry units in brackets", "[calib][csv]") {
  const auto table = CsvTable::fromString("# measured in vessel 3\n"
                                          "time [s], pressure [Pa],flag\n"
                                          "0.0, 1.0e5, 1\n"
                                          "\n"
                                          "1.0e-3, 2.5e5, 0\n",
                                          "test.csv");
  REQUIRE(table.rows() == 2);
  CHECK(table.find("time") == 0);
  CHECK(table.find("time [s]") == 0);
  CHECK(table.find("pressure") == 1);
  CHECK(table.find("flag") == 2);
  CHECK(table.find("density") == -1);
  CHECK(table.unit(0) == "s");
  CHECK(table.unit(1) == "Pa");
  CHECK(table.unit(2).empty());
  CHECK(table.column(1)[1] == 2.5e5);
}

TEST_CASE("Malformed CSV rows are errors naming the file and line", "[calib][csv]") {
  CHECK_THROWS_WITH(CsvTable::fromString("t [s],p [Pa]\n0,1\n1,abc\n", "bad.csv"),
                    Catch::Contains("bad.csv:3") && Catch::Contains("abc"));
  CHECK_THROWS_WITH(CsvTable::fromString("t [s],p [Pa]\n0,1,2\n", "bad.csv"), Catch::Contains("bad.csv:2"));
  CHECK_THROWS_WITH(CsvTable::fromString("t [s],p [Pa]\n0,nan\n", "bad.csv"), Catch::Contains("finite"));
  CHECK_THROWS_AS(CsvTable::load("/nonexistent/x.csv"), blast::Error);
}

TEST_CASE("A CSV written with a byte-order mark reads its first header", "[calib][csv]") {
  const auto table = CsvTable::fromString("\xEF\xBB\xBFtime [s],pressure [Pa]\n0.0,1.0e5\n", "bom.csv");
  CHECK(table.find("time") == 0);
  CHECK(table.unit(0) == "s");
}

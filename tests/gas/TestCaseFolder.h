#pragma once
// A scratch folder name per test case, the same at every run: CTest runs a file's test cases in
// parallel (one process each), and a folder per process was left behind by every run.
#include <catch2/catch.hpp>

#include <cctype>
#include <string>

namespace blast::test {

inline std::string testCaseFolder() {
  std::string name = Catch::getResultCapture().getCurrentTestName();
  for (char &c : name) {
    c = std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
  }
  return name.substr(0, 100);
}

} // namespace blast::test

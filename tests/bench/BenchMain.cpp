// The benchmarks' main: each runs on the heap `blastfdem run` sets up (transparent huge pages
// under a reserved heap, src/cli/LargePages.h), so that its figures are those of the program users
// run (a breaking block's new faces and a crack update's tables otherwise fault in 4 KiB pages).
#include "LargePages.h"

#include <benchmark/benchmark.h>

int main(int argc, char **argv) {
  blast::cli::preferLargePages();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

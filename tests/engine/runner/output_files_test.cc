#include "runner/output_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace haptex {
namespace {

TEST(OutputFiles, DoublesRoundTripExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0, -0.0, 1e-5}) {
    const std::string text = format_double(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  EXPECT_EQ(format_double(std::nan("")), "nan");
}

TEST(OutputFiles, CsvHasHeaderAndRows) {
  const std::string path = std::filesystem::temp_directory_path() / "haptex_csv_test.csv";
  {
    CsvWriter csv;
    csv.open(path, {"a_m", "b_s"});
    for (int i = 0; i < 100000; ++i) {  // several buffer flushes
      const double row[2] = {i * 0.5, std::nan("")};
      csv.write_row(row);
    }
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a_m,b_s");
  std::getline(in, line);
  EXPECT_EQ(line, "0,nan");
  int rows = 1;
  std::string last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 100000);
  EXPECT_EQ(last, "49999.5,nan");
  std::filesystem::remove(path);
}

TEST(OutputFiles, AtomicWriteLeavesNoTemporary) {
  const std::string path = std::filesystem::temp_directory_path() / "haptex_atomic_test.json";
  write_file_atomically(path, "{}\n");
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace haptex

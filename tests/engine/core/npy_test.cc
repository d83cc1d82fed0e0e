// .npy record files: what the writer stores reads back bit for bit, the header is the one NumPy
// documents (magic, version 1.0, 64-byte alignment), a file cut short by a crash still reads with
// the records flushed before it, and malformed files are refused with the file's name.
#include "core/npy.h"

#include "core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace haptex {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("haptex_npy_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<NpyField> kFields = {{"time_s", NpyType::f8}, {"tick", NpyType::i8}, {"finger", NpyType::i4},
                                       {"p_Pa", NpyType::f8, 2, 3}};

struct Read {
  std::vector<std::string> names;
  std::vector<std::vector<double>> records;
};

Read read(const std::string& path) {
  Read r;
  read_npy_records(
      path, [&](const std::vector<std::string>& n) { r.names = n; },
      [&](const std::vector<double>& v) {
        r.records.push_back(v);
        return true;
      });
  return r;
}

TEST(Npy, RecordsReadBackBitForBitWithTheDocumentedHeader) {
  const std::string path = temp_path("roundtrip.npy");
  {
    NpyRecordWriter w;
    w.open(path, kFields);
    EXPECT_EQ(w.record_bytes(), 8u + 8u + 4u + 6u * 8u);
    for (int i = 0; i < 5; ++i) {
      const double v[] = {0.001 * i, static_cast<double>(i + 1000000000000LL), static_cast<double>(i % 2),
                          1.0 / 3.0 + i, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e-300, -7.5, 0.1 * i};
      w.append(v);
    }
  }
  const std::string bytes = slurp(path);
  ASSERT_GE(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(bytes[6], 1);
  EXPECT_EQ(bytes[7], 0);
  const size_t header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  EXPECT_EQ((10 + header_len) % 64, 0u);
  const std::string header = bytes.substr(10, header_len);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_NE(header.find("'descr': [('time_s', '<f8'), ('tick', '<i8'), ('finger', '<i4'), ('p_Pa', '<f8', (2, 3))]"),
            std::string::npos)
      << header;
  EXPECT_NE(header.find("'shape': (5,)"), std::string::npos) << header;
  EXPECT_EQ(bytes.size(), 10 + header_len + 5 * (8 + 8 + 4 + 48));

  const Read r = read(path);
  ASSERT_EQ(r.names.size(), 9u);
  EXPECT_EQ(r.names[3], "p_Pa[0]");
  EXPECT_EQ(r.names[8], "p_Pa[5]");
  ASSERT_EQ(r.records.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const std::vector<double>& v = r.records[static_cast<size_t>(i)];
    EXPECT_EQ(v[0], 0.001 * i);
    EXPECT_EQ(v[1], static_cast<double>(i + 1000000000000LL));
    EXPECT_EQ(v[2], i % 2);
    EXPECT_EQ(v[3], 1.0 / 3.0 + i);
    EXPECT_TRUE(std::signbit(v[4]) && v[4] == 0.0);
    EXPECT_TRUE(std::isnan(v[5]));
    EXPECT_EQ(v[6], 1e-300);
    EXPECT_EQ(v[8], 0.1 * i);
  }
  std::filesystem::remove(path);
}

TEST(Npy, AFileCutShortByACrashReadsWithTheFlushedRecords) {
  const std::string path = temp_path("crash.npy");
  NpyRecordWriter w;
  w.open(path, kFields);
  const double v[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const size_t per_buffer = (1u << 16) / w.record_bytes();
  for (size_t i = 0; i < per_buffer + 10; ++i) w.append(v);  // one buffer flushed, 10 records held
  // a copy now is what a killed process leaves behind
  const std::string copy = temp_path("crash_copy.npy");
  std::filesystem::copy_file(path, copy, std::filesystem::copy_options::overwrite_existing);
  const Read r = read(copy);
  EXPECT_EQ(r.records.size(), per_buffer);
  w.close();
  EXPECT_EQ(read(path).records.size(), per_buffer + 10);
  std::filesystem::remove(path);
  std::filesystem::remove(copy);
}

void expect_refused(const std::string& name, const std::string& content, const std::string& why) {
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << content;
  try {
    read(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(why), std::string::npos) << m;
  }
  std::filesystem::remove(path);
}

std::string with_header(const std::string& dict) {
  std::string h = dict;
  h.append((64 - (10 + h.size() + 1) % 64) % 64, ' ');
  h += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(h.size() & 0xff);
  out += static_cast<char>(h.size() >> 8);
  return out + h;
}

TEST(Npy, MalformedFilesAreRefusedWithTheFileName) {
  expect_refused("empty.npy", "", "not a .npy file");
  expect_refused("text.npy", "time_s,tick\n0,0\n", "not a .npy file");
  expect_refused("plain.npy", with_header("{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }") + std::string(24, '\0'),
                 "expected '['");
  expect_refused("float32.npy", with_header("{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (1,), }") + "abcd",
                 "supported: <f8, <i8, <i4");
  expect_refused("truncated.npy",
                 with_header("{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (3,), }") + std::string(16, '\0'),
                 "truncated");
  expect_refused("fortran.npy", with_header("{'descr': [('a', '<f8')], 'fortran_order': True, 'shape': (0,), }"),
                 "Fortran");
  expect_refused("missing.npy", "\x93NUMPY\x01", "not a .npy file");
  expect_refused("huge.npy",
                 with_header("{'descr': [('a', '<f8', (4096, 4096))], 'fortran_order': False, 'shape': (1,), }"),
                 "implausible");
}

}  // namespace
}  // namespace haptex

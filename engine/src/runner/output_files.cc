#include "runner/output_files.h"

#include "core/errors.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace haptex {

namespace {
constexpr size_t kCsvBufferBytes = 1 << 20;

// Writes the shortest round-trip form of `value` into [first, last); returns the end.
char* put_double(char* first, char* last, double value) {
  if (std::isnan(value)) {
    std::memcpy(first, "nan", 3);
    return first + 3;
  }
  // +0 and small integers (|v| < 1e5, where the plain digits are never longer than the exponent
  // form) are their digits, as std::to_chars writes them
  if (value == 0.0 && !std::signbit(value)) {
    *first = '0';
    return first + 1;
  }
  if (std::abs(value) < 1e5) {
    const auto i = static_cast<int>(value);
    if (static_cast<double>(i) == value && i != 0) return std::to_chars(first, last, i).ptr;
  }
  const auto result = std::to_chars(first, last, value);
  return result.ptr;
}

constexpr size_t kCacheEntries = 4096;  // a power of two
}  // namespace

char* CsvWriter::put_cached(char* out, char* end, double value) {
  unsigned long long bits;
  std::memcpy(&bits, &value, sizeof bits);
  CachedText& e = cache_[static_cast<size_t>((bits * 0x9E3779B97F4A7C15ull) >> 52) & (kCacheEntries - 1)];
  if (e.length != 0 && e.bits == bits) {
    std::memcpy(out, e.text, sizeof e.text);  // the whole slot: the row buffer has room (worst_case)
    return out + e.length;
  }
  char* const stop = put_double(out, end, value);
  const auto length = static_cast<size_t>(stop - out);
  if (length <= sizeof e.text) {
    e.bits = bits;
    e.length = static_cast<unsigned char>(length);
    std::memcpy(e.text, out, length);
  }
  return stop;
}

std::string format_double(double value) {
  char text[64];
  char* end = put_double(text, text + sizeof(text), value);
  return std::string(text, end);
}

void make_directories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError("cannot create directory '" + path + "': " + ec.message());
}

void write_file_atomically(const std::string& path, std::string_view text) {
  const std::string temporary = path + ".tmp";
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) throw InputError("cannot write '" + temporary + "': " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) throw InputError("cannot write '" + temporary + "': disk full?");
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw InputError("cannot rename '" + temporary + "' to '" + path + "': " + ec.message());
}

CsvWriter::~CsvWriter() { close(); }

void CsvWriter::open(const std::string& path, const std::vector<std::string>& columns) {
  close();
  num_columns_ = columns.size();
  if (path.empty()) return;
  path_ = path;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  buffer_.assign(kCsvBufferBytes, '\0');
  cache_.assign(kCacheEntries, CachedText{});
  used_ = 0;
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += "\n";
  std::fwrite(header.data(), 1, header.size(), file_);
}

void CsvWriter::write_row(const double* values) {
  if (!file_) return;
  // Each number takes at most 24 characters plus a separator.
  const size_t worst_case = num_columns_ * 26 + 2;
  if (buffer_.size() - used_ < worst_case) flush_buffer();
  if (buffer_.size() < worst_case) buffer_.resize(worst_case);
  char* out = buffer_.data() + used_;
  char* const end = buffer_.data() + buffer_.size();
  for (size_t i = 0; i < num_columns_; ++i) {
    if (i) *out++ = ',';
    out = put_cached(out, end, values[i]);
  }
  *out++ = '\n';
  used_ = static_cast<size_t>(out - buffer_.data());
}

void CsvWriter::flush_buffer() {
  if (file_ && used_) std::fwrite(buffer_.data(), 1, used_, file_);
  used_ = 0;
}

void CsvWriter::close() {
  if (!file_) return;
  flush_buffer();
  std::fclose(file_);
  file_ = nullptr;
}

EventLog::~EventLog() { close(); }

void EventLog::open(const std::string& path) {
  close();
  if (path.empty()) return;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
}

void EventLog::write(std::string_view json_object) {
  if (!file_) return;
  std::fwrite(json_object.data(), 1, json_object.size(), file_);
  std::fputc('\n', file_);
}

void EventLog::close() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace haptex

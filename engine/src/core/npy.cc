// .npy record files; see npy.h.
#include "core/npy.h"

#include "core/errors.h"

#include <charconv>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

namespace haptex {

namespace {

constexpr char kMagic[] = "\x93NUMPY";  // 6 bytes, then version 1.0
constexpr size_t kPreambleBytes = 10;    // magic, 2 version bytes, 2-byte header length
constexpr size_t kBufferBytes = 1 << 16;

const char* type_code(NpyType t) {
  switch (t) {
    case NpyType::f8: return "<f8";
    case NpyType::i8: return "<i8";
    case NpyType::i4: return "<i4";
  }
  return "<f8";
}

std::string descr(const std::vector<NpyField>& fields) {
  std::string d = "[";
  for (size_t i = 0; i < fields.size(); ++i) {
    const NpyField& f = fields[i];
    d += (i ? ", ('" : "('") + f.name + "', '" + type_code(f.type) + "'";
    if (f.rows > 0) d += ", (" + std::to_string(f.rows) + ", " + std::to_string(f.cols) + ")";
    d += ")";
  }
  return d + "]";
}

// Little-endian stores (the machines this runs on are little-endian; memcpy keeps it defined).
void put_i8(unsigned char* out, double v) {
  const int64_t x = std::isfinite(v) ? static_cast<int64_t>(v) : 0;
  std::memcpy(out, &x, 8);
}
void put_i4(unsigned char* out, double v) {
  const int32_t x = std::isfinite(v) && std::abs(v) < 2147483647.0 ? static_cast<int32_t>(v) : -1;
  std::memcpy(out, &x, 4);
}

}  // namespace

// ---- writer

NpyRecordWriter::~NpyRecordWriter() { close(); }

void NpyRecordWriter::write_header(uint64_t records) {
  // "{'descr': [...], 'fortran_order': False, 'shape': (N,), }", padded with spaces and a newline
  // to header_text_.size() (fixed at open, so the count is rewritten in place); no allocation
  char* out = header_text_.data();
  char* const end = out + header_text_.size();
  std::memcpy(out, header_prefix_.data(), header_prefix_.size());
  out += header_prefix_.size();
  out = std::to_chars(out, end, records).ptr;
  static constexpr char kSuffix[] = ",), }";
  std::memcpy(out, kSuffix, sizeof kSuffix - 1);
  out += sizeof kSuffix - 1;
  std::memset(out, ' ', static_cast<size_t>(end - out));
  header_text_.back() = '\n';
  unsigned char preamble[kPreambleBytes];
  std::memcpy(preamble, kMagic, 6);
  preamble[6] = 1;
  preamble[7] = 0;
  preamble[8] = static_cast<unsigned char>(header_text_.size() & 0xff);
  preamble[9] = static_cast<unsigned char>(header_text_.size() >> 8);
  std::fseek(file_, 0, SEEK_SET);
  std::fwrite(preamble, 1, kPreambleBytes, file_);
  std::fwrite(header_text_.data(), 1, header_text_.size(), file_);
}

void NpyRecordWriter::open(const std::string& path, const std::vector<NpyField>& fields) {
  close();
  fields_ = fields;
  record_bytes_ = 0;
  for (const NpyField& f : fields_) record_bytes_ += f.bytes();
  header_prefix_ = "{'descr': " + descr(fields_) + ", 'fortran_order': False, 'shape': (";
  // room for any uint64 count (20 digits) and the newline, aligned so that the records start at a
  // multiple of 64 bytes
  const size_t least = header_prefix_.size() + 20 + 5 + 1;
  const size_t header_bytes = (kPreambleBytes + least + 63) / 64 * 64 - kPreambleBytes;
  if (header_bytes > 65535) throw InputError("cannot write '" + path + "': too many fields for a .npy header");
  header_text_.assign(header_bytes, ' ');
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  records_written_ = 0;
  buffer_.assign(std::max(kBufferBytes, record_bytes_), 0);
  used_ = 0;
  flush();  // the preamble and a header saying 0 records
}

void NpyRecordWriter::append(const double* values) {
  if (!file_) return;
  if (used_ + record_bytes_ > buffer_.size()) flush();
  unsigned char* out = buffer_.data() + used_;
  size_t k = 0;
  for (const NpyField& f : fields_) {
    const size_t n = f.count();
    switch (f.type) {
      case NpyType::f8:
        std::memcpy(out, values + k, 8 * n);  // (doubles are stored as they are in memory)
        out += 8 * n;
        break;
      case NpyType::i8:
        for (size_t i = 0; i < n; ++i, out += 8) put_i8(out, values[k + i]);
        break;
      case NpyType::i4:
        for (size_t i = 0; i < n; ++i, out += 4) put_i4(out, values[k + i]);
        break;
    }
    k += n;
  }
  used_ += record_bytes_;
}

void NpyRecordWriter::flush() {
  if (!file_) return;
  const uint64_t records = records_written_ + used_ / std::max<size_t>(record_bytes_, 1);
  // the records first, then the header that counts them: a crash in between leaves a header
  // that counts fewer records than the file holds, which loads
  std::fseek(file_, 0, SEEK_END);
  if (used_) std::fwrite(buffer_.data(), 1, used_, file_);
  used_ = 0;
  write_header(records);
  std::fflush(file_);
  records_written_ = records;
}

void NpyRecordWriter::close() {
  if (!file_) return;
  flush();
  std::fclose(file_);
  file_ = nullptr;
}

// ---- reader

namespace {

// A tiny parser for the header's Python literal: the dict NumPy writes, and nothing else.
struct HeaderParser {
  const std::string& text;
  const std::string& path;
  size_t pos = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path + ": not a .npy file haptex can read: " + what + " (header byte " + std::to_string(pos) +
                     " of \"" + text.substr(0, 200) + "\")");
  }
  void skip_space() {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\n' || text[pos] == '\t')) ++pos;
  }
  bool accept(char c) {
    skip_space();
    if (pos < text.size() && text[pos] == c) {
      ++pos;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }
  std::string string_literal() {
    skip_space();
    if (pos >= text.size() || (text[pos] != '\'' && text[pos] != '"')) fail("expected a string");
    const char quote = text[pos++];
    const size_t end = text.find(quote, pos);
    if (end == std::string::npos) fail("unterminated string");
    std::string s = text.substr(pos, end - pos);
    pos = end + 1;
    return s;
  }
  long integer() {
    skip_space();
    size_t used = 0;
    long v = 0;
    try {
      v = std::stol(text.substr(pos, 24), &used);
    } catch (const std::exception&) {
      fail("expected an integer");
    }
    pos += used;
    return v;
  }
  std::vector<long> int_tuple() {
    expect('(');
    std::vector<long> out;
    while (!accept(')')) {
      out.push_back(integer());
      if (!accept(',')) {
        expect(')');
        break;
      }
    }
    return out;
  }
  std::string word() {
    skip_space();
    const size_t start = pos;
    while (pos < text.size() && std::isalpha(static_cast<unsigned char>(text[pos]))) ++pos;
    return text.substr(start, pos - start);
  }
};

// One little-endian value at `at`, which then moves past it.
template <class T>
T load(const unsigned char*& at) {
  T v;
  std::memcpy(&v, at, sizeof v);
  at += sizeof v;
  return v;
}

}  // namespace

void read_npy_records(const std::string& path,
                      const std::function<void(const std::vector<std::string>&)>& on_header,
                      const std::function<bool(const std::vector<double>&)>& on_record) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  unsigned char preamble[kPreambleBytes];
  if (!in.read(reinterpret_cast<char*>(preamble), kPreambleBytes) || std::memcmp(preamble, kMagic, 6) != 0)
    throw InputError(path + ": not a .npy file (no \\x93NUMPY magic)");
  if (preamble[6] != 1 && preamble[6] != 2 && preamble[6] != 3)
    throw InputError(path + ": .npy format version " + std::to_string(preamble[6]) + " is not supported (1 to 3 are)");
  size_t header_bytes = preamble[8] | (static_cast<size_t>(preamble[9]) << 8);
  if (preamble[6] >= 2) {  // versions 2 and 3: a 4-byte length
    unsigned char more[2];
    if (!in.read(reinterpret_cast<char*>(more), 2)) throw InputError(path + ": truncated .npy preamble");
    header_bytes |= (static_cast<size_t>(more[0]) << 16) | (static_cast<size_t>(more[1]) << 24);
  }
  if (header_bytes > (1u << 20)) throw InputError(path + ": .npy header of " + std::to_string(header_bytes) + " bytes is implausible");
  std::string text(header_bytes, '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(header_bytes))) throw InputError(path + ": truncated .npy header");

  HeaderParser p{text, path};
  std::vector<NpyField> fields;
  bool fortran = false;
  long records = -1;
  p.expect('{');
  while (!p.accept('}')) {
    const std::string key = p.string_literal();
    p.expect(':');
    if (key == "descr") {
      p.expect('[');
      while (!p.accept(']')) {
        p.expect('(');
        NpyField f;
        f.name = p.string_literal();
        p.expect(',');
        const std::string type = p.string_literal();
        if (type == "<f8") f.type = NpyType::f8;
        else if (type == "<i8") f.type = NpyType::i8;
        else if (type == "<i4") f.type = NpyType::i4;
        else p.fail("field '" + f.name + "' has type '" + type + "'; supported: <f8, <i8, <i4");
        if (p.accept(',')) {
          const std::vector<long> shape = p.int_tuple();
          if (shape.empty() || shape.size() > 2 || shape[0] <= 0 || (shape.size() == 2 && shape[1] <= 0) ||
              shape[0] > 4096 || (shape.size() == 2 && shape[1] > 4096))
            p.fail("field '" + f.name + "' has an unsupported shape");
          f.rows = static_cast<int>(shape[0]);
          f.cols = shape.size() == 2 ? static_cast<int>(shape[1]) : 1;
        }
        p.expect(')');
        fields.push_back(f);
        if (!p.accept(',')) {
          p.expect(']');
          break;
        }
      }
    } else if (key == "fortran_order") {
      const std::string w = p.word();
      if (w != "False" && w != "True") p.fail("fortran_order is neither True nor False");
      fortran = w == "True";
    } else if (key == "shape") {
      const std::vector<long> shape = p.int_tuple();
      if (shape.size() != 1 || shape[0] < 0) p.fail("expected a one-dimensional array of records");
      records = shape[0];
    } else {
      p.fail("unexpected key '" + key + "'");
    }
    if (!p.accept(',')) {
      p.expect('}');
      break;
    }
  }
  if (fields.empty()) throw InputError(path + ": the .npy file has no structured dtype (no record fields)");
  if (records < 0) throw InputError(path + ": the .npy header has no shape");
  if (fortran) throw InputError(path + ": Fortran-ordered .npy files are not supported");

  std::vector<std::string> names;
  size_t record_bytes = 0;
  for (const NpyField& f : fields) {
    record_bytes += f.bytes();
    if (f.rows == 0) {
      names.push_back(f.name);
    } else {
      for (size_t k = 0; k < f.count(); ++k) names.push_back(f.name + "[" + std::to_string(k) + "]");
    }
  }
  if (record_bytes > (16u << 20))
    throw InputError(path + ": a record of " + std::to_string(record_bytes) + " bytes is implausible (at most 16 MiB)");
  on_header(names);
  std::vector<unsigned char> raw(record_bytes);
  std::vector<double> values(names.size());
  for (long r = 0; r < records; ++r) {
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(record_bytes)))
      throw InputError(path + ": truncated: the header counts " + std::to_string(records) + " records, the file ends in record " +
                       std::to_string(r));
    const unsigned char* at = raw.data();
    size_t k = 0;
    for (const NpyField& f : fields) {
      for (size_t i = 0; i < f.count(); ++i) {
        switch (f.type) {
          case NpyType::f8: values[k++] = load<double>(at); break;
          case NpyType::i8: values[k++] = static_cast<double>(load<int64_t>(at)); break;
          case NpyType::i4: values[k++] = static_cast<double>(load<int32_t>(at)); break;
        }
      }
    }
    if (!on_record(values)) return;
  }
}

}  // namespace haptex

// Small text helpers for the sweep files: deterministic number formatting, CSV cells, shell
// quoting and compact id lists. Everything here is a pure function of its arguments, so the
// merged summary is the same bytes whatever machine, shard count or job count produced it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace haptex::sweep {

// Shortest text that reads back to the same double ("0.1", "1e-05", "3"); "nan", "inf", "-inf".
std::string format_number(double value);

// A strict decimal number ([+-]digits[.digits][e[+-]digits]), or nothing.
std::optional<double> parse_number(std::string_view text);
// An unsigned decimal integer, or nothing.
std::optional<uint64_t> parse_unsigned(std::string_view text);

// One CSV cell (RFC 4180): quoted, with doubled quotes, when it holds a comma, quote or newline.
std::string csv_cell(std::string_view text);

// `text` in single quotes for a POSIX shell ("it's" -> 'it'\''s').
std::string shell_quote(std::string_view text);

// Multi-line text on one line: each newline (and the spaces around it) becomes " | ".
std::string one_line(std::string_view text);

// The first line of `text` (without the newline).
std::string first_line(std::string_view text);

// Sorted ids as ranges: {0,1,2,5,7,8} -> "0-2, 5, 7-8".
std::string id_ranges(const std::vector<uint64_t>& sorted_ids);

}  // namespace haptex::sweep

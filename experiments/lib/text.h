#pragma once
// Reading the texts of the command line and of configuration files: lists
// and numbers, each parsed as a whole (no trailing characters accepted).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rli::text {

// "a, b;c" split at `separator`, every item trimmed of spaces and tabs. An
// empty text gives no item, and a separator at the very end no empty item
// ("a;b;" is {"a", "b"}); one in the middle does ("a;;b" is {"a", "", "b"}).
std::vector<std::string> split(const std::string& text, char separator);

// The whole text as an integer in [lo, hi]; nothing when it is empty, has
// other characters after the digits, or is out of range.
std::optional<long long> parse_integer(const std::string& text, long long lo, long long hi);

// The whole text as a finite number (leading spaces allowed); nothing otherwise.
std::optional<double> parse_number(const std::string& text);

// "a,b,c" into finite numbers. Returns false, with the offending item in
// bad_item, on a malformed one.
bool parse_number_list(const std::string& text, std::vector<double>& out, std::string& bad_item);

}  // namespace rli::text

#define BOOST_TEST_MODULE text
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

// The one reader of lists and numbers in command lines and configuration
// files, and the number format of messages.

#include "experiments/lib/text.h"
#include "rlinterface/format_number.h"

using Strings = std::vector<std::string>;

BOOST_AUTO_TEST_CASE(split_trims_items_and_drops_only_a_final_empty_one) {
  BOOST_TEST(rli::text::split(" 12:p, v ;6:\tp\t", ';') == (Strings{"12:p, v", "6:\tp"}));
  BOOST_TEST(rli::text::split("a;;b", ';') == (Strings{"a", "", "b"}));
  BOOST_TEST(rli::text::split("a;b;", ';') == (Strings{"a", "b"}));
  BOOST_TEST(rli::text::split("", ';').empty());
  BOOST_TEST(rli::text::split("  ", ',') == (Strings{""}));
}

BOOST_AUTO_TEST_CASE(integers_are_read_whole_and_in_range) {
  BOOST_TEST(rli::text::parse_integer("12", 1, 100).value() == 12);
  BOOST_TEST(rli::text::parse_integer("-3", -5, 5).value() == -3);
  for (const char* bad : {"", "12x", "1.5", "x", "0", "101", "99999999999999999999999"})
    BOOST_TEST(!rli::text::parse_integer(bad, 1, 100).has_value(), "accepted '" << bad << "'");
}

BOOST_AUTO_TEST_CASE(numbers_are_read_whole_and_finite) {
  BOOST_TEST(rli::text::parse_number("0.06").value() == 0.06);
  BOOST_TEST(rli::text::parse_number(" -1e-3").value() == -1e-3);
  for (const char* bad : {"", "0.1x", "inf", "nan", "1e999", "--1", "."})
    BOOST_TEST(!rli::text::parse_number(bad).has_value(), "accepted '" << bad << "'");
  std::vector<double> v;
  std::string item;
  BOOST_TEST(rli::text::parse_number_list("1, 1,-1.75 ,1.75", v, item));
  BOOST_TEST(v == (std::vector<double>{1.0, 1.0, -1.75, 1.75}));
  BOOST_TEST(!rli::text::parse_number_list("1,,2", v, item));
  BOOST_TEST(item.empty());
  BOOST_TEST(!rli::text::parse_number_list("1,two,3", v, item));
  BOOST_TEST(item == "two");
}

BOOST_AUTO_TEST_CASE(numbers_in_messages_read_as_written) {
  BOOST_TEST(rli::format_number(0.06) == "0.06");
  BOOST_TEST(rli::format_number(0.0) == "0");
  BOOST_TEST(rli::format_number(-1.0) == "-1");
  BOOST_TEST(rli::format_number(2000.0) == "2000");
  BOOST_TEST(rli::format_number(1e-7) == "1e-07");
  BOOST_TEST(rli::format_number(0.1 + 0.2) == "0.3");  // 15 digits: not 0.30000000000000004
  BOOST_TEST(rli::format_number(std::numeric_limits<double>::infinity()) == "inf");
}

#include "experiments/lib/cli.h"

#include <boost/program_options.hpp>

#include <cmath>
#include <exception>
#include <sstream>
#include <iostream>

namespace po = boost::program_options;

namespace rli::cli {

int guarded_main(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << name << ": error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const po::error& e) {
    std::cerr << name << ": error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

void reject_percent(const std::string& where, const std::string& text) {
  if (text.find('%') != std::string::npos)
    throw UsageError(where + ": the character '%' is not accepted in option names or values");
}

void reject_percent(int argc, char* argv[]) {
  for (int i = 1; i < argc; ++i) reject_percent("argument '" + std::string(argv[i]) + "'", argv[i]);
}

bool parse_number_list(const std::string& text, std::vector<double>& out, std::string& bad_item) {
  out.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      bad_item = item;
      return false;
    }
    out.push_back(v);
  }
  return true;
}

std::string format_number(double v) {
  std::ostringstream o;
  o.precision(15);
  o << v;
  return o.str();
}

bool parse_command_line(int argc, char* argv[], const po::options_description& options, po::variables_map& vm) {
  reject_percent(argc, argv);
  po::store(po::command_line_parser(argc, argv).options(options).run(), vm);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace rli::cli

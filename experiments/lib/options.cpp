#include "experiments/lib/options.h"

#include "experiments/lib/cli.h"

#include <boost/program_options.hpp>
#include <sstream>
#include <stdexcept>

namespace po = boost::program_options;

namespace rli {

OptionGroup::OptionGroup(std::string prefix, std::string caption)
    : prefix_(std::move(prefix)), description_(std::make_unique<po::options_description>(caption)) {
  if (prefix_.empty() || prefix_.find_first_of(". \t=[]") != std::string::npos)
    throw std::invalid_argument("option prefix '" + prefix_ + "': accepted: a non-empty name without '.', '=', '[', ']' or spaces");
}

OptionGroup::~OptionGroup() = default;

void OptionGroup::add(const std::string& key, double& field, const std::string& help, const std::string& shown) {
  description_->add_options()(name(key).c_str(),
                              po::value(&field)->default_value(field, shown.empty() ? format_number(field) : shown),
                              help.c_str());
}

void OptionGroup::add(const std::string& key, int& field, const std::string& help) {
  description_->add_options()(name(key).c_str(), po::value(&field)->default_value(field), help.c_str());
}

void OptionGroup::add(const std::string& key, bool& field, const std::string& help) {
  description_->add_options()(name(key).c_str(), po::value(&field)->default_value(field, field ? "true" : "false"),
                              help.c_str());
}

void OptionGroup::add(const std::string& key, std::size_t& field, const std::string& help) {
  description_->add_options()(name(key).c_str(), po::value(&field)->default_value(field), help.c_str());
}

void OptionGroup::add(const std::string& key, std::string& field, const std::string& help) {
  description_->add_options()(name(key).c_str(), po::value(&field)->default_value(field), help.c_str());
}

void OptionGroup::add_choice(const std::string& key, const std::string& shown,
                             std::function<void(const std::string&)> set, const std::string& help) {
  description_->add_options()(name(key).c_str(),
                              po::value<std::string>()->default_value(shown)->notifier(std::move(set)),
                              help.c_str());
}

}  // namespace rli

#pragma once
// The options of one registered component (an environment or an
// approximator): each a key of the INI section [prefix] and the command-line
// option --prefix.key, bound to a field of the component's parameter struct,
// with its help text. A registration declares its options through this class
// and never sees Boost.program_options.
//
//   void mountain_car_options(rli::OptionGroup& o, MountainCarParameters& p) {
//     o.add("thrust", p.thrust, "force per unit of action (> 0)");
//   }
//
// The fields must outlive the parse; values are written when the options are
// read, and the component's validate() runs after that.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace boost::program_options {
class options_description;
}

namespace rli {

class OptionGroup {
 public:
  // prefix: "pendulum" gives --pendulum.key and [pendulum] key = ...
  OptionGroup(std::string prefix, std::string caption);
  ~OptionGroup();
  OptionGroup(const OptionGroup&) = delete;
  OptionGroup& operator=(const OptionGroup&) = delete;

  // `shown`: the default as --help prints it (e.g. "2pi"); empty: the value.
  void add(const std::string& key, double& field, const std::string& help, const std::string& shown = "");
  void add(const std::string& key, int& field, const std::string& help);
  void add(const std::string& key, bool& field, const std::string& help);
  void add(const std::string& key, std::size_t& field, const std::string& help);
  void add(const std::string& key, std::string& field, const std::string& help);

  // A named choice: the option takes one of the names; `set` converts it
  // (and throws std::invalid_argument for anything else). `shown` is the
  // current value's name.
  void add_choice(const std::string& key, const std::string& shown, std::function<void(const std::string&)> set,
                  const std::string& help);
  // The same for an enumeration, from its names.
  template <class E>
  void add_choice(const std::string& key, E& field, std::vector<std::pair<std::string, E>> names,
                  const std::string& help) {
    std::string shown, accepted;
    for (const auto& [name, value] : names) {
      if (value == field) shown = name;
      accepted += accepted.empty() ? "" : ", ";
      accepted += name;
    }
    const std::string option = prefix_ + "." + key;
    add_choice(key, shown, [&field, names, option, accepted](const std::string& s) {
      for (const auto& [name, value] : names)
        if (name == s) {
          field = value;
          return;
        }
      throw std::invalid_argument(option + " = '" + s + "' is not accepted; accepted: " + accepted);
    }, help);
  }

  const std::string& prefix() const { return prefix_; }
  // The group for the experiment layer's parser.
  boost::program_options::options_description& description() { return *description_; }

 private:
  std::string name(const std::string& key) const { return prefix_ + "." + key; }
  std::string prefix_;
  std::unique_ptr<boost::program_options::options_description> description_;
};

}  // namespace rli

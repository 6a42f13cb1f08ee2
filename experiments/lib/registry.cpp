#include "experiments/lib/registry.h"

#include <algorithm>

namespace rli {

void register_builtins();  // experiments/lib/builtin_registrations.cpp

namespace {

struct Registry {
  std::vector<EnvironmentType> environments;
  std::vector<ApproximatorType> approximators;
};

// The built-in registrations are made on first use, through the same calls
// as a user's; a flag rather than a static initialiser, since they call
// back into registry().
Registry& registry() {
  static Registry r;
  static bool builtins = false;
  if (!builtins) {
    builtins = true;
    register_builtins();
  }
  return r;
}

void check_name(const std::string& name, const char* what) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!ok)
    throw std::invalid_argument(std::string(what) + " name '" + name +
                                "' is not accepted; accepted: letters, digits, '_' and '-'");
}

template <class T>
void add_or_replace(std::vector<T>& list, T type) {
  for (auto& t : list)
    if (t.name == type.name) {
      t = std::move(type);
      return;
    }
  list.push_back(std::move(type));
}

template <class T>
std::string names_of(const std::vector<T>& list) {
  std::string s;
  for (const auto& t : list) {
    s += s.empty() ? "" : ", ";
    s += t.name;
  }
  return s;
}

}  // namespace

namespace {

// An environment's name and an approximator's section are both option
// prefixes: they must not meet each other or the general sections.
void check_prefix_free(const std::string& prefix, const std::string& owner, bool environment) {
  const Registry& r = registry();
  bool taken = prefix == "sarsa";
  if (environment) {
    for (const auto& a : r.approximators) taken = taken || a.section == prefix;
  } else {
    for (const auto& e : r.environments) taken = taken || e.name == prefix;
    for (const auto& a : r.approximators) taken = taken || (a.section == prefix && a.name != owner);
  }
  if (taken)
    throw std::invalid_argument("option prefix '" + prefix + "' of " + owner +
                                " is taken (by sarsa or another registration); accepted: an unused name");
}

}  // namespace

void register_environment(EnvironmentType type) {
  check_name(type.name, "environment");
  check_prefix_free(type.name, "environment " + type.name, true);
  if (!type.defaults || !type.make)
    throw std::invalid_argument("environment '" + type.name + "': a registration needs defaults and make");
  add_or_replace(registry().environments, std::move(type));
}

void register_approximator(ApproximatorType type) {
  check_name(type.name, "approximator");
  check_name(type.section, "approximator option section");
  check_prefix_free(type.section, type.name, false);
  if (!type.defaults || !type.make_agent)
    throw std::invalid_argument("approximator '" + type.name + "': a registration needs defaults and make_agent");
  add_or_replace(registry().approximators, std::move(type));
}

const EnvironmentType& environment_type(const std::string& name) {
  for (const auto& t : registry().environments)
    if (t.name == name) return t;
  throw std::invalid_argument("environment = " + name + " is not accepted; accepted: " + environment_list());
}

const ApproximatorType& approximator_type(const std::string& name) {
  for (const auto& t : registry().approximators)
    if (t.name == name) return t;
  throw std::invalid_argument("approximator = " + name + " is not accepted; accepted: " + approximator_list());
}

bool has_environment(const std::string& name) {
  const auto& l = registry().environments;
  return std::any_of(l.begin(), l.end(), [&](const auto& t) { return t.name == name; });
}

bool has_approximator(const std::string& name) {
  const auto& l = registry().approximators;
  return std::any_of(l.begin(), l.end(), [&](const auto& t) { return t.name == name; });
}

std::vector<std::string> environment_names() {
  std::vector<std::string> n;
  for (const auto& t : registry().environments) n.push_back(t.name);
  return n;
}

std::vector<std::string> approximator_names() {
  std::vector<std::string> n;
  for (const auto& t : registry().approximators) n.push_back(t.name);
  return n;
}

std::string environment_list() { return names_of(registry().environments); }
std::string approximator_list() { return names_of(registry().approximators); }

}  // namespace rli

#include "lib/config.h"

#include <boost/any.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "lib/cli.h"

namespace po = boost::program_options;

namespace rli {

std::string config_dir() { return RLI_CONFIG_DIR; }

std::string ExperimentConfig::id() const {
  if (approximator == "lqr") return environment + "/lqr";
  return environment + "/" + approximator + "/" + skewing;
}

void ExperimentConfig::validate() const {
  auto bad = [](const std::string& option, const std::string& value, const std::string& accepted) {
    throw cli::UsageError(option + " = " + value + " is not accepted; accepted: " + accepted);
  };
  if (environment != "double_integrator" && environment != "pendulum")
    bad("environment", environment, "double_integrator, pendulum");
  if (approximator != "lqr" && approximator != "cmac" && approximator != "instance_based" &&
      approximator != "case_based")
    bad("approximator", approximator, "lqr, cmac, instance_based, case_based");
  if (approximator == "lqr" && environment != "double_integrator")
    bad("approximator", approximator, "lqr only with environment = double_integrator");
  if (skewing != "uniform" && skewing != "nonuniform") bad("skewing", skewing, "uniform, nonuniform");
  if (skew_normalisation != "range" && skew_normalisation != "raw")
    bad("skew_normalisation", skew_normalisation, "range, raw");
  if (replications < 1 || replications > 1000000) bad("replications", std::to_string(replications), "1 to 1000000");
  if (trials < 1 || trials > 100000000) bad("trials", std::to_string(trials), "1 to 100000000");
  if (report_trial < 0 || report_trial > trials)
    bad("report_trial", std::to_string(report_trial), "0 (the last trial) to trials = " + std::to_string(trials));
  if (max_steps < 1 || max_steps > 100000000) bad("max_steps", std::to_string(max_steps), "1 to 100000000");
  if (threads < 0 || threads > 1024) bad("threads", std::to_string(threads), "0 (all cores) to 1024");
  if (action_levels < 1 || action_levels > 100000) bad("sarsa.action_levels", std::to_string(action_levels), "1 to 100000");
  if (action_placement != "midpoints" && action_placement != "endpoints")
    bad("sarsa.action_placement", action_placement, "midpoints, endpoints");
  if (cmac_intervals < 1 || cmac_intervals > 100000) bad("cmac.intervals", std::to_string(cmac_intervals), "1 to 100000");
  if (cmac_offsets != "uniform" && cmac_offsets != "asymmetric") bad("cmac.offsets", cmac_offsets, "uniform, asymmetric");
  try {
    sarsa.validate();
    double_integrator.validate();
    pendulum.validate();
    instance.validate();
    case_based.validate();
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
}

po::options_description experiment_options(ExperimentConfig& c) {
  po::options_description general("Experiment (INI: keys before any section)");
  general.add_options()
      ("environment", po::value(&c.environment)->default_value(c.environment), "double_integrator | pendulum")
      ("approximator", po::value(&c.approximator)->default_value(c.approximator),
       "lqr | cmac | instance_based | case_based")
      ("skewing", po::value(&c.skewing)->default_value(c.skewing),
       "uniform (no skewing) | nonuniform (signed k-th roots, section 4)")
      ("skew_exponents", po::value(&c.skew_exponents)->default_value(c.skew_exponents),
       "k per variable, state variables then the action, e.g. 3,2,2 for p^(1/3), v^(1/2), a^(1/2); each > 0")
      ("skew_normalisation", po::value(&c.skew_normalisation)->default_value(c.skew_normalisation),
       "range: skew the variable normalised by its range and map back | raw: skew the raw value")
      ("replications", po::value(&c.replications)->default_value(c.replications), "independent replications (>= 1)")
      ("trials", po::value(&c.trials)->default_value(c.trials), "trials per replication (>= 1)")
      ("report_trial", po::value(&c.report_trial)->default_value(c.report_trial),
       "trial summarised in the JSON (1..trials; 0 = the last)")
      ("max_steps", po::value(&c.max_steps)->default_value(c.max_steps), "decision steps per trial (>= 1)")
      ("time_limit_terminal", po::value(&c.time_limit_terminal)->default_value(c.time_limit_terminal),
       "true: the step limit is a terminal state (zero future value); false: the trial is cut, the agent bootstraps")
      ("seed", po::value(&c.seed)->default_value(c.seed), "base seed; replication r uses the stream (seed, r)")
      ("threads", po::value(&c.threads)->default_value(c.threads), "worker threads (0 = all cores); results do not depend on it");

  po::options_description sarsa("SARSA(lambda) and the one-step search [sarsa]");
  sarsa.add_options()
      ("sarsa.alpha", po::value(&c.sarsa.alpha)->default_value(c.sarsa.alpha), "learning rate (> 0)")
      ("sarsa.gamma", po::value(&c.sarsa.gamma)->default_value(c.sarsa.gamma), "discount factor [0, 1]")
      ("sarsa.lambda", po::value(&c.sarsa.lambda)->default_value(c.sarsa.lambda), "trace decay [0, 1]")
      ("sarsa.epsilon", po::value(&c.sarsa.epsilon)->default_value(c.sarsa.epsilon),
       "probability of a uniformly random action [0, 1]")
      ("sarsa.trace_cutoff", po::value(&c.sarsa.trace_cutoff)->default_value(c.sarsa.trace_cutoff),
       "traces below this are dropped from the active list [0, 1)")
      ("sarsa.learning", po::value(&c.sarsa.learning)->default_value(c.sarsa.learning),
       "false: act greedily without learning (evaluate a --load-agent agent)")
      ("sarsa.action_levels", po::value(&c.action_levels)->default_value(c.action_levels),
       "candidate actions of the one-step search (>= 1)")
      ("sarsa.action_placement", po::value(&c.action_placement)->default_value(c.action_placement),
       "midpoints: lo + (i + 1/2)(hi - lo)/N | endpoints: N values from lo to hi inclusive");

  auto& d = c.double_integrator;
  po::options_description di("Double integrator, section 5.1 [double_integrator]");
  di.add_options()
      ("double_integrator.dt", po::value(&d.dt)->default_value(d.dt), "integration step, s (> 0)")
      ("double_integrator.substeps", po::value(&d.substeps)->default_value(d.substeps),
       "integration steps per decision step (>= 1)")
      ("double_integrator.p0", po::value(&d.p0)->default_value(d.p0), "start position")
      ("double_integrator.v0", po::value(&d.v0)->default_value(d.v0), "start velocity")
      ("double_integrator.a_min", po::value(&d.a_min)->default_value(d.a_min), "lowest acceleration (< a_max)")
      ("double_integrator.a_max", po::value(&d.a_max)->default_value(d.a_max), "highest acceleration")
      ("double_integrator.p_bound", po::value(&d.p_bound)->default_value(d.p_bound), "fails when |p| > p_bound (> 0)")
      ("double_integrator.v_bound", po::value(&d.v_bound)->default_value(d.v_bound), "fails when |v| > v_bound (> 0)")
      ("double_integrator.failure_penalty", po::value(&d.failure_penalty)->default_value(d.failure_penalty),
       "extra cost on leaving the bounds (>= 0)")
      ("double_integrator.check_every_substep",
       po::value(&d.check_every_substep)->default_value(d.check_every_substep),
       "check the bounds after every integration step (else once per decision step)");

  auto& p = c.pendulum;
  po::options_description pe("Pendulum swing-up, section 5.2 [pendulum]");
  pe.add_options()
      ("pendulum.dt", po::value(&p.dt)->default_value(p.dt), "integration step, s (> 0)")
      ("pendulum.substeps", po::value(&p.substeps)->default_value(p.substeps), "integration steps per decision step (>= 1)")
      ("pendulum.theta0", po::value(&p.theta0)->default_value(p.theta0, "-pi"), "start angle (0 = upright)")
      ("pendulum.omega0", po::value(&p.omega0)->default_value(p.omega0), "start angular velocity")
      ("pendulum.alpha_min", po::value(&p.alpha_min)->default_value(p.alpha_min), "lowest angular acceleration")
      ("pendulum.alpha_max", po::value(&p.alpha_max)->default_value(p.alpha_max), "highest angular acceleration")
      ("pendulum.mass", po::value(&p.mass)->default_value(p.mass, "1/3"), "m (> 0)")
      ("pendulum.length", po::value(&p.length)->default_value(p.length), "l (> 0)")
      ("pendulum.gravity", po::value(&p.gravity)->default_value(p.gravity), "g (>= 0)")
      ("pendulum.omega_bound", po::value(&p.omega_bound)->default_value(p.omega_bound, "2pi"),
       "fails when |omega| exceeds this (> 0)")
      ("pendulum.signed_bound", po::value(&p.signed_bound)->default_value(p.signed_bound),
       "true: fail only when omega > omega_bound, as printed in section 5.2")
      ("pendulum.failure_penalty", po::value(&p.failure_penalty)->default_value(p.failure_penalty),
       "extra cost on failing (>= 0; the paper names none)")
      ("pendulum.check_every_substep", po::value(&p.check_every_substep)->default_value(p.check_every_substep),
       "check the bound after every integration step");

  po::options_description cm("CMAC, section 3.3.2 and Tables 1, 4 [cmac]");
  cm.add_options()
      ("cmac.tilings", po::value(&c.cmac_tilings)->default_value(c.cmac_tilings),
       "tiling groups COUNT:VAR,VAR,...;... (VAR/N sets N intervals); empty: Table 1's 12:x1,x2,u;12:x1,x2;6:x1;6:x2")
      ("cmac.intervals", po::value(&c.cmac_intervals)->default_value(c.cmac_intervals), "intervals per variable (>= 1)")
      ("cmac.offsets", po::value(&c.cmac_offsets)->default_value(c.cmac_offsets),
       "uniform: tiling k of N displaced k/N of a tile on every variable | asymmetric: k(2i+1)/N on variable i")
      ("cmac.memory_size", po::value(&c.cmac_memory_size)->default_value(c.cmac_memory_size),
       "0: one weight per tile | > 0: hash tiles into this many weights")
      ("cmac.wrap_periodic", po::value(&c.cmac_wrap_periodic)->default_value(c.cmac_wrap_periodic),
       "tile periodic variables (the pendulum's angle) cyclically");

  po::options_description all;
  all.add(general).add(sarsa).add(di).add(pe).add(cm);
  add_instance_based_options(all, c.instance);
  add_case_based_options(all, c.case_based);
  return all;
}

namespace {

std::string any_to_string(const boost::any& v) {
  std::ostringstream o;
  o.precision(17);
  if (const auto* x = boost::any_cast<double>(&v)) o << *x;
  else if (const auto* x = boost::any_cast<int>(&v)) o << *x;
  else if (const auto* x = boost::any_cast<long>(&v)) o << *x;
  else if (const auto* x = boost::any_cast<std::uint64_t>(&v)) o << *x;
  else if (const auto* x = boost::any_cast<std::string>(&v)) o << *x;
  else if (const auto* x = boost::any_cast<bool>(&v)) o << (*x ? "true" : "false");
  else o << "?";
  return o.str();
}

void parse_file(const std::string& path, const po::options_description& options, po::variables_map& vm) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw cli::UsageError("config file '" + path + "' is a folder; accepted: an INI file");
  std::ifstream file(path);
  if (!file) throw cli::UsageError("cannot read config file '" + path + "'");
  std::stringstream in;
  in << file.rdbuf();
  {
    std::istringstream lines(in.str());
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n)
      cli::reject_percent("config file '" + path + "', line " + std::to_string(n), line.substr(0, line.find('#')));
  }
  try {
    po::store(po::parse_config_file(in, options, /*allow_unregistered=*/false), vm);
  } catch (const po::error& e) {
    throw cli::UsageError("config file '" + path + "': " + e.what());
  }
}

void finish(po::variables_map& vm, ExperimentConfig& c) {
  po::notify(vm);
  try {
    finish_memory_options(c.instance, c.case_based);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  c.effective.clear();
  for (const auto& [name, value] : vm) c.effective[name] = any_to_string(value.value());
  c.validate();
}

}  // namespace

bool load_config(int argc, char* argv[], const std::string& program, const std::string& description,
                 const std::string& default_config, ExperimentConfig& c) {
  std::string config_path;
  po::options_description top(program + ": " + description + "\n\nUsage: " + program +
                               " [--config FILE] [--option value ...]\n"
                               "Every option can be set in the INI file or on the command line "
                               "(command line wins).\n\nGeneral");
  top.add_options()
      ("help,h", "print this help and exit")
      ("config,c", po::value(&config_path)->default_value(default_config),
       "INI file with the configuration (experiments/configs/)")
      ("output,o", po::value(&c.output)->default_value(c.output),
       "result folder (trials.csv, summary.json); default results/<id>")
      ("save-agent", po::value(&c.save_agent)->default_value(c.save_agent),
       "at the end, write every replication's learned approximator (weights or cases) to FILE")
      ("load-agent", po::value(&c.load_agent)->default_value(c.load_agent),
       "start every replication from the agents in FILE (saved by --save-agent with the same configuration); "
       "with --sarsa.learning false, evaluate them greedily");
  po::options_description all = experiment_options(c);
  all.add(top);
  po::variables_map vm;
  cli::reject_percent(argc, argv);
  try {
    po::store(po::command_line_parser(argc, argv).options(all).run(), vm);
  } catch (const po::error& e) {
    throw cli::UsageError(e.what());
  }
  if (vm.count("help")) {
    std::cout << top << "\n" << experiment_options(c) << "\n";
    return false;
  }
  const std::string path = vm["config"].as<std::string>();
  if (!path.empty()) parse_file(path, all, vm);
  try {
    finish(vm, c);
  } catch (const po::error& e) {
    throw cli::UsageError(e.what());
  }
  if (c.output.empty()) {
    c.output = "results/" + c.id();
  }
  return true;
}

ExperimentConfig config_from_file(const std::string& path, const std::vector<std::string>& overrides) {
  ExperimentConfig c;
  po::options_description all = experiment_options(c);
  po::variables_map vm;
  for (const auto& o : overrides) cli::reject_percent("argument '" + o + "'", o);
  try {
    po::store(po::command_line_parser(overrides).options(all).run(), vm);
  } catch (const po::error& e) {
    throw cli::UsageError(e.what());
  }
  parse_file(path, all, vm);
  try {
    finish(vm, c);
  } catch (const po::error& e) {
    throw cli::UsageError(e.what());
  }
  return c;
}

}  // namespace rli

// experiments/lqr: the optimal controller of section 5.1.1 on the double
// integrator, from p = 1, v = 0 for one 200-step trial. Prints the
// cumulative cost (Table 6, row "Optimal") and writes the trajectory
// (time, p, v, a, cumulative cost) as CSV: the data behind Figures 10, 11.

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <iostream>

#include "agents/lqr_agent.h"
#include "environments/double_integrator.h"
#include "experiments/lib/cli.h"
#include "experiments/lib/output_file.h"
#include "rlinterface/simulation.h"

namespace po = boost::program_options;

namespace {

// Records every decision step of the trial.
class TrajectoryRecorder final : public rli::Simulation {
 public:
  struct Row {
    double t, p, v, a, cumulative_cost;
  };
  explicit TrajectoryRecorder(double decision_dt) : decision_dt_(decision_dt) {}
  void collect_data(const rli::Sensation& s, const rli::Action& a, const rli::Sensation* next_s,
                    double reward) override {
    const auto& x = rli::real_state(s, 2);
    rows.push_back({decision_dt_ * static_cast<double>(rows.size()), x[0], x[1], rli::real_action(a, 1)[0], cost_});
    cost_ -= reward;
    if (next_s != rli::TERMINAL_STATE) final_state = rli::real_state(*next_s, 2);
  }
  rli::RealVector final_state{0.0, 0.0};
  double cost() const { return cost_; }
  std::vector<Row> rows;

 private:
  double decision_dt_;
  double cost_ = 0.0;
};

}  // namespace

int main(int argc, char* argv[]) {
  return rli::cli::guarded_main("lqr", [&]() -> int {
    rli::DoubleIntegratorParameters env_parameters;
    long max_steps = 200;
    std::string output;
    po::options_description options(
        "lqr: the LQR controller of section 5.1.1 on the double integrator (one trial).\n"
        "Prints the cumulative cost; writes the trajectory as CSV.\n\nOptions");
    options.add_options()
        ("help,h", "print this help and exit")
        ("output,o", po::value(&output)->default_value("results/lqr_trajectory.csv"),
         "trajectory CSV (columns time,p,v,a,cumulative_cost); '-' for none")
        ("max-steps", po::value(&max_steps)->default_value(200), "decision steps in the trial (> 0)")
        ("p0", po::value(&env_parameters.p0)->default_value(1.0), "start position")
        ("v0", po::value(&env_parameters.v0)->default_value(0.0), "start velocity");
    po::variables_map vm;
    if (!rli::cli::parse_command_line(argc, argv, options, vm)) return 0;
    rli::cli::require_range("--max-steps", max_steps, 1L, 100000000L);

    rli::DoubleIntegrator environment(env_parameters);
    rli::LqrAgent agent(rli::LqrParameters::double_integrator());
    TrajectoryRecorder simulation(environment.parameters().dt * environment.parameters().substeps);
    simulation.init(agent, environment);
    simulation.trials(1, max_steps);

    if (!std::isfinite(simulation.cost()))
      throw std::runtime_error(std::string("the cumulative cost is ") + (simulation.cost() > 0 ? "inf" : "not finite") +
                               " (beyond double precision); accepted: a start state whose cost is finite");
    const auto& P = agent.solution().P;
    const auto& K = agent.solution().K;
    std::printf("LQR gain K = [%.6f %.6f] (state p, v); P = [[%.6f %.6f] [%.6f %.6f]]\n", K(0, 0), K(0, 1),
                P(0, 0), P(0, 1), P(1, 0), P(1, 1));
    std::printf("steps: %ld\n", static_cast<long>(simulation.trial_steps()));
    std::printf("cumulative cost: %.4f\n", simulation.cost());

    if (output != "-") {
      rli::OutputFile file(output);
      file.stream() << "time,p,v,a,cumulative_cost\n";
      for (const auto& r : simulation.rows)
        file.stream() << r.t << ',' << r.p << ',' << r.v << ',' << r.a << ',' << r.cumulative_cost << '\n';
      // The state the trial ends in; no action is taken there.
      const double t_end = static_cast<double>(simulation.trial_steps()) * environment.parameters().dt *
                           environment.parameters().substeps;
      file.stream() << t_end << ',' << simulation.final_state[0] << ',' << simulation.final_state[1] << ",,"
                    << simulation.cost() << '\n';
      file.commit();
      std::printf("trajectory: %s\n", output.c_str());
    }
    return 0;
  });
}

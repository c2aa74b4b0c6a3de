#pragma once
// Time integration of a ChamberNetwork. ARKODE's ARKStep (IMEX additive Runge-Kutta: conduit
// exchange implicit with a sparse KLU Jacobian, wall work and bodies explicit) is hidden behind
// this class: no SUNDIALS type appears in the interface.
//
// Events: detonation cells are scheduled times (the integrator stops exactly there, adds the
// cell's gas and restarts the method); a body leaving its bore is an ARKODE root (located to
// round-off, then the network fires it and the method restarts). Neither is stepped over.
//
// A network changed between two advanceTo calls (see ChamberNetwork.h, "Growing during a run"):
//   network.addChamber(...); network.addConduit(...); network.setConduitOpen(k, false);
//   network.setExternalVolume(i, t, V, dVdt); network.setConduitGeometry(k, g);
//   integrator.restart();
//   integrator.advanceTo(t + dt);
// restart() carries the state over to the new layout exactly (ChamberNetwork::carryState),
// resizes ARKODE's memory in place (ARKStepResize: the step size, options and statistics are
// kept), rebuilds the Jacobian pattern, the sparse matrix and the KLU solver (so its symbolic
// analysis is redone), the tolerances and the root functions. Without a structural change (values
// changed: a volume law, a geometry, a conduit opened or closed) the state is continuous and the
// one-step method goes on as it is, with its step size and Jacobian; its error test meets the change.
// advanceTo carries a structural change over by itself; state() has the old layout until then.
#include "blast/gas/ChamberNetwork.h"

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace blast::gas {

// Where each implicit stage's Newton iteration starts.
enum class NewtonPredictor {
  previousSolution, // the last step's solution (ARKODE's default, its "trivial" predictor)
  // the last step's interpolant extrapolated to the stage (ARKODE's maximum-order predictor): a
  // network of small crack chambers converges in fewer iterations and fails fewer steps, but a
  // chamber emptied into a vacuum is followed far longer before its step collapses
  extrapolated,
};

struct IntegratorOptions {
  double startTime = 0.0;           // s
  double relativeTolerance = 1e-8;  // 1
  double absoluteTolerance = 1e-10; // 1, relative to each component's scale (ChamberNetwork::stateScales)
  double maxStep = 0.0;             // s, 0: no limit
  double initialStep = 0.0;         // s, 0: ARKODE's estimate
  // Newton iterations per implicit stage before ARKODE calls it a convergence failure (cuts the
  // step 4x and takes a new Jacobian); ARKODE's default 3.
  int maxNewtonIterations = 3;
  NewtonPredictor predictor = NewtonPredictor::previousSolution;
  long maxSteps = 10000000; // per advanceTo
};

struct IntegratorStatistics {
  long steps = 0;
  long failedSteps = 0;
  long explicitRhsEvaluations = 0;
  long implicitRhsEvaluations = 0;
  long newtonIterations = 0; // since the last resize (ARKODE's solver objects are new then)
  long linearSetups = 0;     // since the last resize
  long jacobianEvaluations = 0;
  long restarts = 0; // of the method: after events and structural changes
  long resizes = 0;  // the network changed structure during the run
};

// What an integrator needs to go on exactly from where restartMethod() left it, with the
// network's own ChamberNetwork::dynamicState (a run's restart file holds both).
struct IntegratorCheckpoint {
  double time = 0.0;
  std::vector<double> state;
  double step = 0.0; // the first step of the method started there (0: ARKODE's estimate)
  std::size_t nextDetonation = 0;
  IntegratorStatistics statistics;
};

struct IntegratorEvent {
  double time = 0.0;
  std::string name; // "detonation", "<body>_exit"
};

class NetworkIntegrator {
public:
  NetworkIntegrator(ChamberNetwork &network, const IntegratorOptions &options);
  // Resumes a checkpoint of a network built the same way, its dynamic state restored.
  NetworkIntegrator(ChamberNetwork &network, const IntegratorOptions &options,
                    const IntegratorCheckpoint &from);
  ~NetworkIntegrator();
  NetworkIntegrator(const NetworkIntegrator &) = delete;
  NetworkIntegrator &operator=(const NetworkIntegrator &) = delete;

  // Advances to `time`, handling every event on the way. Throws SolverError on failure.
  void advanceTo(double time);
  [[nodiscard]] double time() const;
  [[nodiscard]] std::span<const double> state() const;
  [[nodiscard]] IntegratorStatistics statistics() const;
  // Events that happened in the last advanceTo.
  [[nodiscard]] const std::vector<IntegratorEvent> &events() const;
  // Restart after the network was changed from outside: values (a volume, a conduit geometry or
  // opening) or structure (chambers, conduits, bodies added), see above.
  void restart();
  // Starts the method afresh at the current time and state from the step size it had reached, as
  // a run resumed from a checkpoint there does: runs call it after each record, so that a run
  // restarted from any record goes on bit for bit as the one that did not stop. Costs a Jacobian
  // and a KLU analysis per record.
  void restartMethod();
  // The integrator's state; only right after restartMethod() (or construction).
  [[nodiscard]] IntegratorCheckpoint checkpoint() const;
  // Called every few thousand steps inside advanceTo (time, steps so far): a run's progress report
  // between its records, when its steps are small.
  void setProgressObserver(std::function<void(double time, long steps)> observer);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace blast::gas

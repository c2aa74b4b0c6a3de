#include "blast/gas/NetworkIntegrator.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace blast::gas {
namespace {
constexpr long kChunkSteps = 2000; // ARKODE steps per ARKStepEvolve call

// Adds the counters ARKODE keeps per method (the others are the integrator's own).
void addMethodCounts(IntegratorStatistics &to, const IntegratorStatistics &from) {
  to.steps += from.steps;
  to.failedSteps += from.failedSteps;
  to.explicitRhsEvaluations += from.explicitRhsEvaluations;
  to.implicitRhsEvaluations += from.implicitRhsEvaluations;
  to.newtonIterations += from.newtonIterations;
  to.linearSetups += from.linearSetups;
}
} // namespace

struct NetworkIntegrator::Impl {
  ChamberNetwork &network;
  IntegratorOptions options;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector tolerances = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  void *arkode = nullptr;
  double t = 0.0;
  std::size_t nextDetonation = 0;
  std::size_t scheduledDetonations = 0;
  std::uint64_t structureVersion = 0;
  int rootCount = 0;
  long resizes = 0;
  std::vector<IntegratorEvent> events;
  long restarts = 0;
  // Counted here: ARKODE's Jacobian counter restarts with each new linear solver (each resize).
  long jacobianCalls = 0;
  long chunks = 0;          // chunks of steps in a row that ended short of their stop
  long collapsedChunks = 0; // of them, in a row, those whose step predicts far beyond the budget
  std::function<void(double, long)> observer;
  IntegratorStatistics base; // of the methods before the current one
  double startStep = 0.0;    // the current method's first step (0: ARKODE's estimate)
  // The first exception thrown inside a callback; rethrown once ARKODE returns.
  std::exception_ptr failure;
  std::string lastRecoverable;
  std::vector<int> chamberSlots; // the state entries (mass; energy next) of each chamber with a state
  std::vector<double> accepted;  // the last accepted state (with the extrapolated predictor)

  Impl(ChamberNetwork &net, const IntegratorOptions &opts) : network(net), options(opts) {}
  ~Impl() {
    if (arkode != nullptr) {
      ARKStepFree(&arkode);
    }
    if (linearSolver != nullptr) {
      SUNLinSolFree(linearSolver);
    }
    if (jacobian != nullptr) {
      SUNMatDestroy(jacobian);
    }
    if (tolerances != nullptr) {
      N_VDestroy(tolerances);
    }
    if (y != nullptr) {
      N_VDestroy(y);
    }
    if (context != nullptr) {
      SUNContext_Free(&context);
    }
  }
  Impl(const Impl &) = delete;
  Impl &operator=(const Impl &) = delete;

  [[nodiscard]] std::span<double> view(N_Vector v) const {
    return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
  }

  // Exceptions become return codes at the C boundary: a non-physical trial state is
  // recoverable (ARKODE retries with a smaller step); anything else is fatal.
  template <class Action> int guarded(Action &&action) noexcept {
    try {
      action();
      return 0;
    } catch (const SolverError &e) {
      lastRecoverable = e.what();
      return 1;
    } catch (...) {
      if (!failure) {
        failure = std::current_exception();
      }
      return -1;
    }
  }

  static int explicitPart(sunrealtype time, N_Vector state, N_Vector rate, void *user) noexcept {
    auto *self = static_cast<Impl *>(user);
    return self->guarded([&] { self->network.explicitRhs(time, self->view(state), self->view(rate)); });
  }
  static int implicitPart(sunrealtype time, N_Vector state, N_Vector rate, void *user) noexcept {
    auto *self = static_cast<Impl *>(user);
    return self->guarded([&] { self->network.implicitRhs(time, self->view(state), self->view(rate)); });
  }
  static int jacobianOf(sunrealtype time, N_Vector state, N_Vector /*rate*/, SUNMatrix matrix, void *user,
                        N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) noexcept {
    auto *self = static_cast<Impl *>(user);
    ++self->jacobianCalls;
    return self->guarded([&] {
      const SparsePattern &pattern = self->network.jacobianPattern();
      sunindextype *columns = SUNSparseMatrix_IndexPointers(matrix);
      sunindextype *rows = SUNSparseMatrix_IndexValues(matrix);
      std::copy(pattern.columnStart.begin(), pattern.columnStart.end(), columns);
      std::copy(pattern.rowIndex.begin(), pattern.rowIndex.end(), rows);
      std::span<double> values(SUNSparseMatrix_Data(matrix), pattern.rowIndex.size());
      self->network.implicitJacobian(time, self->view(state), values);
    });
  }
  // The last accepted state, which the stage predictor keeps its predictions near.
  static int afterStep(sunrealtype /*time*/, N_Vector state, void *user) noexcept {
    auto *self = static_cast<Impl *>(user);
    const auto y = self->view(state);
    self->accepted.assign(y.begin(), y.end());
    return 0;
  }
  // The extrapolated predictor runs a chamber that empties or cools fast (a crack chamber of a few
  // micrograms beside a vent) below zero mass or energy, where Newton's first evaluation fails and
  // the step is cut again and again (Example 3 at 14.05 ms). Where it would more than halve a
  // chamber's mass or energy, the stage starts from the last accepted state instead.
  static int predictStage(sunrealtype /*time*/, N_Vector prediction, void *user) noexcept {
    auto *self = static_cast<Impl *>(user);
    const auto z = self->view(prediction);
    if (self->accepted.size() != z.size()) {
      return 0;
    }
    for (const int slot : self->chamberSlots) {
      const auto m = static_cast<std::size_t>(slot), e = m + 1;
      if (z[m] < 0.5 * self->accepted[m] || z[e] < 0.5 * self->accepted[e]) {
        z[m] = self->accepted[m];
        z[e] = self->accepted[e];
      }
    }
    return 0;
  }
  // What predictStage reads, after a start or a resize (the chambers' slots) and a reset (the state).
  void followLayout() {
    if (options.predictor != NewtonPredictor::extrapolated) {
      return;
    }
    chamberSlots.clear();
    for (int i = 0; i < network.chamberCount(); ++i) {
      if (network.chamberSlot(i) >= 0) {
        chamberSlots.push_back(network.chamberSlot(i));
      }
    }
    keepAccepted();
  }
  void keepAccepted() {
    if (options.predictor == NewtonPredictor::extrapolated) {
      const auto state = view(y);
      accepted.assign(state.begin(), state.end());
    }
  }
  static int roots(sunrealtype time, N_Vector state, sunrealtype *g, void *user) noexcept {
    auto *self = static_cast<Impl *>(user);
    return self->guarded([&] {
      self->network.rootFunctions(time, self->view(state),
                                  std::span<double>(g, static_cast<std::size_t>(self->network.rootCount())));
    });
  }

  void check(int flag, const char *what) {
    if (failure) {
      std::rethrow_exception(failure);
    }
    if (flag < 0) {
      std::string message = std::string("gas network integration failed in ") + what + ": " +
                            ARKStepGetReturnFlagName(flag) + " at t = " + numberText(t) + " s";
      if (!lastRecoverable.empty()) {
        message += " (last rejected state: " + lastRecoverable + ")";
      }
      throw SolverError(message);
    }
  }

  // A new run from the network's initial state, or (`from`) one resumed from a checkpoint.
  void create(const IntegratorCheckpoint *from) {
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    const auto n = static_cast<sunindextype>(network.stateSize());
    y = N_VNew_Serial(n, context);
    tolerances = N_VNew_Serial(n, context);
    if (y == nullptr || tolerances == nullptr) {
      throw SolverError("could not allocate the gas network state");
    }
    structureVersion = network.structureVersion();
    scheduledDetonations = network.detonations().size();
    if (from == nullptr) {
      const auto y0 = network.initialState();
      std::copy(y0.begin(), y0.end(), view(y).begin());
      t = options.startTime;
      applyDetonationsUpTo(t);
      startMethod(options.initialStep);
      return;
    }
    if (from->state.size() != network.stateSize() || from->nextDetonation > scheduledDetonations) {
      throw Error("gas network checkpoint: its state has " + std::to_string(from->state.size()) +
                  " entries and " + std::to_string(from->nextDetonation) + " cells fired, this network " +
                  std::to_string(network.stateSize()) + " and " + std::to_string(scheduledDetonations) +
                  " cells (a checkpoint of another model?)");
    }
    std::copy(from->state.begin(), from->state.end(), view(y).begin());
    t = from->time;
    nextDetonation = from->nextDetonation;
    base = from->statistics;
    jacobianCalls = from->statistics.jacobianEvaluations;
    restarts = from->statistics.restarts;
    resizes = from->statistics.resizes;
    startMethod(from->step);
  }

  // A new ARKODE memory (and linear solver) at (t, y) whose first step is `step` (0: ARKODE's
  // estimate): nothing of an earlier method's history (error estimates, Jacobian, KLU pivots)
  // carries over, so the same (t, y, step) always continues alike.
  void startMethod(double step) {
    if (arkode != nullptr) {
      addMethodCounts(base, arkodeStatistics());
      ARKStepFree(&arkode);
    }
    startStep = step;
    arkode = ARKStepCreate(explicitPart, implicitPart, t, y, context);
    if (arkode == nullptr) {
      throw SolverError("ARKStepCreate failed");
    }
    check(ARKStepSetUserData(arkode, this), "ARKStepSetUserData");
    check(ARKStepSetErrHandlerFn(arkode, reportArkode, nullptr), "ARKStepSetErrHandlerFn");
    setTolerances();
    attachLinearSolver();
    check(ARKStepSetMaxNumSteps(arkode, std::min(options.maxSteps, kChunkSteps)), "ARKStepSetMaxNumSteps");
    if (options.maxStep > 0.0) {
      check(ARKStepSetMaxStep(arkode, options.maxStep), "ARKStepSetMaxStep");
    }
    if (step > 0.0) {
      check(ARKStepSetInitStep(arkode, step), "ARKStepSetInitStep");
    }
    initRoots();
    followLayout();
    if (options.predictor == NewtonPredictor::extrapolated) {
      check(ARKStepSetPostprocessStepFn(arkode, afterStep), "ARKStepSetPostprocessStepFn");
      check(ARKStepSetStagePredictFn(arkode, predictStage), "ARKStepSetStagePredictFn");
    }
  }

  // After a record: the method starts afresh from the step it was about to take.
  void restartMethod() {
    if (network.structureVersion() != structureVersion) {
      resize();
    }
    sunrealtype step = 0.0;
    ARKStepGetCurrentStep(arkode, &step);
    if (arkodeStatistics().steps == 0) {
      step = startStep; // no step since the last start: the same start again
    }
    startMethod(step);
    ++restarts;
  }

  // ARKODE's counters for the current method (since startMethod).
  [[nodiscard]] IntegratorStatistics arkodeStatistics() const {
    IntegratorStatistics s;
    ARKStepGetNumSteps(arkode, &s.steps);
    ARKStepGetNumErrTestFails(arkode, &s.failedSteps);
    ARKStepGetNumRhsEvals(arkode, &s.explicitRhsEvaluations, &s.implicitRhsEvaluations);
    ARKStepGetNumNonlinSolvIters(arkode, &s.newtonIterations);
    ARKStepGetNumLinSolvSetups(arkode, &s.linearSetups);
    return s;
  }

  void setTolerances() {
    const auto scales = network.stateScales();
    auto tol = view(tolerances);
    for (std::size_t i = 0; i < scales.size(); ++i) {
      tol[i] = options.absoluteTolerance * scales[i];
    }
    check(ARKStepSVtolerances(arkode, options.relativeTolerance, tolerances), "ARKStepSVtolerances");
    // Set with the tolerances: after a resize ARKODE's Newton solver is a new one.
    check(ARKStepSetMaxNonlinIters(arkode, options.maxNewtonIterations), "ARKStepSetMaxNonlinIters");
    // ARKODE's predictor 1 extrapolates the last step's interpolant to the stage; 0 starts each
    // stage's Newton iteration from the last step's solution.
    check(ARKStepSetPredictorMethod(arkode, options.predictor == NewtonPredictor::extrapolated ? 1 : 0),
          "ARKStepSetPredictorMethod");
  }

  // A new matrix and a new KLU solver for the network's current pattern: KLU's symbolic analysis
  // is done at the first setup of a solver and then reused, so a changed pattern needs a new one.
  void attachLinearSolver() {
    const auto n = static_cast<sunindextype>(network.stateSize());
    const SparsePattern &pattern = network.jacobianPattern();
    SUNMatrix matrix = SUNSparseMatrix(
        n, n, static_cast<sunindextype>(std::max<std::size_t>(pattern.rowIndex.size(), 1)), CSC_MAT, context);
    SUNLinearSolver solver = matrix == nullptr ? nullptr : SUNLinSol_KLU(y, matrix, context);
    if (matrix == nullptr || solver == nullptr) {
      if (matrix != nullptr) {
        SUNMatDestroy(matrix);
      }
      throw SolverError("could not create the sparse KLU linear solver");
    }
    // AMD (on A + A^T) rather than SUNDIALS' default COLAMD: the Jacobian's pattern is symmetric
    // but for the vented-mass and -energy rows (a conduit couples both its chambers both ways),
    // and a hub chamber joined to many crack chambers is ordered last. Coupled Example 3 at
    // 0.3 ms (183 states, 2415 entries): 1364 entries in L against 5593 with COLAMD, and each
    // refactorisation costs accordingly.
    if (SUNLinSol_KLUSetOrdering(solver, 0) != SUNLS_SUCCESS) {
      SUNLinSolFree(solver);
      SUNMatDestroy(matrix);
      throw SolverError("could not set the KLU ordering");
    }
    // ARKODE drops its interface to the old solver here; the old objects are ours to free after.
    const int flag = ARKStepSetLinearSolver(arkode, solver, matrix);
    std::swap(linearSolver, solver);
    std::swap(jacobian, matrix);
    if (solver != nullptr) {
      SUNLinSolFree(solver);
    }
    if (matrix != nullptr) {
      SUNMatDestroy(matrix);
    }
    check(flag, "ARKStepSetLinearSolver");
    check(ARKStepSetJacFn(arkode, jacobianOf), "ARKStepSetJacFn");
    // No rescaling of the Newton correction by 2 / (1 + gamma / gamma_old) when the step changed
    // since the last matrix setup: that assumes the stiff part dominates the iteration matrix,
    // while chambers with little or no conduit flow have M - gamma J ~ I. There it makes the
    // first correction wrong by the relative change of gamma, and the Newton test (scaled by the
    // convergence rate of earlier, exact solves) accepts it: after each step shortened to land on
    // an output time the solution drifted by ~1e-7 at rtol 1e-10 (the external-volume test).
    check(ARKStepSetLinearSolutionScaling(arkode, SUNFALSE), "ARKStepSetLinearSolutionScaling");
  }

  void initRoots() {
    rootCount = network.rootCount();
    if (rootCount > 0) {
      check(ARKStepRootInit(arkode, rootCount, roots), "ARKStepRootInit");
      check(ARKStepSetNoInactiveRootWarn(arkode), "ARKStepSetNoInactiveRootWarn");
    }
  }

  // The network changed structure since the state was built: carry the state over and rebuild
  // everything sized by it. ARKStepResize rather than a new ARKODE memory: it keeps the step size
  // (the solution is continuous across the change, only new components appear), every option and
  // the cumulative statistics; the vectors it owns are re-cloned from the new state.
  void resize() {
    if (network.detonations().size() != scheduledDetonations) {
      throw Error("charges cannot be added to a gas network during a run");
    }
    std::vector<double> grown = network.carryState(t, view(y));
    const auto n = static_cast<sunindextype>(grown.size());
    N_Vector state = N_VNew_Serial(n, context);
    N_Vector tol = N_VNew_Serial(n, context);
    if (state == nullptr || tol == nullptr) {
      if (state != nullptr) {
        N_VDestroy(state);
      }
      throw SolverError("could not allocate the resized gas network state");
    }
    std::copy(grown.begin(), grown.end(), view(state).begin());
    N_VDestroy(y);
    N_VDestroy(tolerances);
    y = state;
    tolerances = tol;
    structureVersion = network.structureVersion();
    ++resizes;
    if (arkodeStatistics().steps == 0) {
      // A method that has not stepped yet (just started after a record) starts again at the new
      // size: ARKODE allocates its stage vectors at the first step, and resizing before it leaves
      // them missing.
      startMethod(startStep);
      ++restarts;
      return;
    }
    check(ARKStepResize(arkode, y, 1.0, t, nullptr, nullptr), "ARKStepResize");
    setTolerances();
    attachLinearSolver();
    if (network.rootCount() != rootCount) {
      initRoots();
    }
    followLayout();
    ++restarts;
  }

  void applyDetonationsUpTo(double time) {
    const auto &schedule = network.detonations();
    bool any = false;
    while (nextDetonation < schedule.size() && schedule[nextDetonation].time <= time) {
      network.applyDetonation(schedule[nextDetonation], view(y));
      ++nextDetonation;
      any = true;
    }
    if (any) {
      events.push_back({time, "detonation"});
    }
  }

  // After an event (a detonation cell: the state jumps) the first step is estimated afresh.
  void reset() {
    check(ARKStepSetInitStep(arkode, options.initialStep > 0.0 ? options.initialStep : 0.0),
          "ARKStepSetInitStep");
    check(ARKStepReset(arkode, t, y), "ARKStepReset");
    keepAccepted(); // the layout is the same
    ++restarts;
  }

  // Changed values with a continuous state (a coupling's next macro step: new volume rates, a
  // conduit's geometry): the right-hand side changes, the state does not. The method is one-step,
  // so it goes on as it is (its step size, its Jacobian until Newton asks for a new one) and the
  // error test meets the change; a reset would force a new Jacobian and KLU factorisation and a
  // fresh climb of the step size at every macro step.
  void restart() {
    if (network.structureVersion() != structureVersion) {
      resize();
    }
  }

  // ARKODE's own messages as its default handler prints them, except the end of a chunk of steps
  // (ARK_TOO_MUCH_WORK), which advanceTo continues from.
  static void reportArkode(int code, const char *module, const char *function, char *message,
                           void * /*data*/) noexcept {
    if (code != ARK_TOO_MUCH_WORK) {
      std::fprintf(stderr, "\n[%s %s] %s\n  %s\n\n", module, code == ARK_WARNING ? "WARNING" : "ERROR",
                   function, message);
    }
  }

  static std::string seconds(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g s", value);
    return text;
  }

  // After a chunk of kChunkSteps steps that ended short of its stop: the progress observer runs and
  // the step budget and a collapsed step are checked (the trajectory is the same as in one call).
  void continueAfterChunk(double chunkStart, double stop) {
    const long chunk = std::min(options.maxSteps, kChunkSteps);
    ++chunks;
    long steps = 0;
    ARKStepGetNumSteps(arkode, &steps);
    steps += base.steps;
    sunrealtype step = 0.0;
    ARKStepGetCurrentStep(arkode, &step);
    if (chunks * chunk >= options.maxSteps) {
      throw SolverError("gas network integration took " + std::to_string(chunks * chunk) +
                        " steps without reaching t = " + seconds(stop) + " (at t = " + seconds(t) +
                        ", step " + seconds(step) + ")");
    }
    // At this chunk's mean step, how many more steps the stop is away; far beyond the budget in
    // three chunks running, the step has collapsed.
    const double mean = (t - chunkStart) / static_cast<double>(chunk);
    const double remaining = mean > 0.0 ? (stop - t) / mean : std::numeric_limits<double>::infinity();
    collapsedChunks = remaining > 100.0 * static_cast<double>(options.maxSteps) ? collapsedChunks + 1 : 0;
    if (collapsedChunks >= 3) {
      char count[32];
      std::snprintf(count, sizeof count, "%.3g", remaining);
      throw SolverError(
          "gas network integration: the time step collapsed to " + seconds(step) + " at t = " + seconds(t) +
          "; reaching t = " + seconds(stop) + " would take about " + count + " more steps (budget " +
          std::to_string(options.maxSteps) +
          "): a chamber far smaller than what its conduits carry, or a state the EOS hardly resolves?");
    }
    if (observer) {
      observer(t, steps);
    }
  }

  void advanceTo(double target) {
    events.clear();
    chunks = 0;
    collapsedChunks = 0;
    if (network.structureVersion() != structureVersion) {
      resize();
    }
    const auto &schedule = network.detonations();
    while (t < target) {
      const double stop =
          nextDetonation < schedule.size() ? std::min(target, schedule[nextDetonation].time) : target;
      if (stop <= t) {
        applyDetonationsUpTo(t);
        reset();
        continue;
      }
      check(ARKStepSetStopTime(arkode, stop), "ARKStepSetStopTime");
      sunrealtype reached = t;
      const double chunkStart = t;
      const int flag = ARKStepEvolve(arkode, stop, y, &reached, ARK_NORMAL);
      t = reached;
      if (flag == ARK_TOO_MUCH_WORK && !failure) {
        // A chunk of steps ended short of the stop: ARKODE goes on from where it is.
        continueAfterChunk(chunkStart, stop);
        continue;
      }
      chunks = 0;
      collapsedChunks = 0;
      check(flag, "ARKStepEvolve");
      if (flag == ARK_ROOT_RETURN) {
        std::vector<int> found(static_cast<std::size_t>(network.rootCount()), 0);
        check(ARKStepGetRootInfo(arkode, found.data()), "ARKStepGetRootInfo");
        for (int i = 0; i < network.rootCount(); ++i) {
          if (found[static_cast<std::size_t>(i)] != 0) {
            events.push_back({t, network.fireRoot(i, t, view(y))});
          }
        }
        reset();
      } else if (nextDetonation < schedule.size() && t >= schedule[nextDetonation].time) {
        applyDetonationsUpTo(t);
        reset();
      }
    }
  }
};

NetworkIntegrator::NetworkIntegrator(ChamberNetwork &network, const IntegratorOptions &options)
    : impl_(std::make_unique<Impl>(network, options)) {
  impl_->create(nullptr);
}

NetworkIntegrator::NetworkIntegrator(ChamberNetwork &network, const IntegratorOptions &options,
                                     const IntegratorCheckpoint &from)
    : impl_(std::make_unique<Impl>(network, options)) {
  impl_->create(&from);
}

void NetworkIntegrator::restartMethod() {
  impl_->restartMethod();
}

IntegratorCheckpoint NetworkIntegrator::checkpoint() const {
  if (impl_->arkodeStatistics().steps != 0) {
    throw Error("NetworkIntegrator::checkpoint: only right after restartMethod()");
  }
  IntegratorCheckpoint c;
  c.time = impl_->t;
  const auto y = impl_->view(impl_->y);
  c.state.assign(y.begin(), y.end());
  c.step = impl_->startStep;
  c.nextDetonation = impl_->nextDetonation;
  c.statistics = statistics();
  return c;
}

NetworkIntegrator::~NetworkIntegrator() = default;

void NetworkIntegrator::advanceTo(double time) {
  impl_->advanceTo(time);
}
double NetworkIntegrator::time() const {
  return impl_->t;
}
std::span<const double> NetworkIntegrator::state() const {
  return impl_->view(impl_->y);
}
const std::vector<IntegratorEvent> &NetworkIntegrator::events() const {
  return impl_->events;
}
void NetworkIntegrator::restart() {
  impl_->restart();
}
void NetworkIntegrator::setProgressObserver(std::function<void(double, long)> observer) {
  impl_->observer = std::move(observer);
}

IntegratorStatistics NetworkIntegrator::statistics() const {
  IntegratorStatistics s = impl_->arkodeStatistics();
  addMethodCounts(s, impl_->base);
  s.jacobianEvaluations = impl_->jacobianCalls;
  s.restarts = impl_->restarts;
  s.resizes = impl_->resizes;
  return s;
}

} // namespace blast::gas

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiCommunicator.h
 * @brief The ranks of one distributed request deciding together, before each collective,
 * whether they can all go on (private to the parallel module, not wrapped).
 *
 * In MPI a rank that returns early while the others enter a collective leaves them waiting for
 * ever. So a distributed run never returns on one rank alone: at each stage boundary every rank
 * calls Proceed with its own status (ok, or failed), and one reduction (the lowest failed rank,
 * over all ranks) decides for all. On a failure every rank gets false and ends the request with
 * empty outputs; rank 0 prints the one error, naming the rank that failed first, the stage and
 * that rank's own message (sent to every rank by one broadcast, only on failure).
 *
 * While a request's communicator lives, the errors raised on the filter on this rank (its
 * vtkErrorMacro, the piece's serial run's, the checks') are held, not printed: the failing
 * rank's message is the one Proceed sends. A message that no Proceed reported is printed by its
 * rank when the communicator ends, so none is lost. The filter's RequestData then returns 1
 * (vtkLaplaceBeltramiDistribution::EndedTogether), so VTK's executive prints no "returned
 * failure" line on each rank.
 *
 * Same compares a description across the ranks (the input's point arrays, the settings), one
 * 64-bit hash per rank gathered, and fails the ranks whose description differs from the first
 * participating rank's.
 *
 * Test-only fault hook: the environment variable LAPLACEBELTRAMI_TEST_FAULT=<rank>:<stage>
 * makes Proceed fail on that rank at that stage, as a real failure there would. The stages are
 * the names passed to Proceed: settings, arrays, piece (its coordinates, its ghosts and cloud),
 * run (the serial run on the piece), memory (the operator on the piece within the memory limit),
 * rows (the global rows of the distinct points), factorization (entering the distributed
 * factorization, or after it for the linear solves), eigensolve, solve (the linear solves),
 * check (the filters' own checks, Agree), export and solver; and "exception", which throws
 * std::bad_alloc in the rank's first own step between two decisions (Local). The hook exists
 * only for the MPI fault tests (Testing/MPI/TestLaplaceBeltramiMPIFaults.cxx); nothing sets it
 * otherwise.
 */
#ifndef vtkLaplaceBeltramiCommunicator_h
#define vtkLaplaceBeltramiCommunicator_h

#include "vtkSmartPointer.h"

#include <functional>
#include <memory>
#include <string>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkMPIController;
class vtkObject;

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
class Communicator
{
public:
  /// Holds the errors raised on `self` until the communicator ends. No communication.
  Communicator(vtkAlgorithm* self, vtkMPIController* controller);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  /// Whether every rank can go on past `stage`: `ok` is this rank's status, `why` its message
  /// (else the last error held on this rank). False on every rank when any rank failed, after
  /// rank 0 printed "<what>: process r of n failed (<stage>): <its message>." (r the lowest
  /// failed rank), or "<what> on all n processes (<stage>): <message>." when every rank failed
  /// (a decision all ranks make alike). One reduction, and one broadcast on failure. Collective.
  bool Proceed(const char* what, const char* stage, bool ok, const std::string& why = {});

  /// Proceed with the status "this rank's `description` is the one of the first rank where
  /// `takesPart`" (a rank that does not take part, e.g. one without points, agrees with any);
  /// `kind` names the description in the message. Collective.
  bool Same(const char* what, const char* stage, const char* kind, const std::string& description,
    bool takesPart);

  /// Whether a Proceed decided that the request ends on every rank.
  bool Ended() const { return this->EndedFlag; }

  /// The communicator of the distributed request under way on this thread, or null.
  static Communicator* Current();

  /// The slot that holds the communicator of a request (the parallel back-end's, one per
  /// request): during its Scope the request's runs make their communicator there (Open) and
  /// find it (Current).
  struct Scope
  {
    explicit Scope(std::unique_ptr<Communicator>& slot);
    ~Scope();
    std::unique_ptr<Communicator>* Saved;
  };

  /// The communicator in the current slot, made for `self` at the first call (once the input
  /// is known to be distributed), or null outside a Scope.
  static Communicator* Open(vtkAlgorithm* self, vtkMPIController* controller);

  /// Whether the test-only fault hook names this rank and `stage`.
  bool Fault(const char* stage) const;

private:
  static void Hold(vtkObject* caller, unsigned long event, void* client, void* call);
  void Print(const std::string& message);

  vtkAlgorithm* Self;
  vtkMPIController* Controller;
  int Rank = 0;
  int Size = 1;
  vtkSmartPointer<vtkCallbackCommand> Observer;
  unsigned long Tag = 0;
  std::string Held; // the last error held on this rank and not reported yet
  bool EndedFlag = false;
};

/// Runs a rank's own step between two decisions (`step` returns 1 on success): an exception
/// thrown in it (out of memory, a library's) becomes a failure with its message (held), so that
/// the rank still reaches the next decision instead of leaving the others waiting in it.
int Local(vtkAlgorithm* self, const char* what, const std::function<int()>& step);

/// The current communicator's Proceed (vtkLaplaceBeltramiMPI::detail::Controller() when no
/// request made one: a temporary communicator). Collective.
bool Proceed(vtkAlgorithm* self, const char* what, const char* stage, bool ok,
  const std::string& why = {});
}
}

#endif

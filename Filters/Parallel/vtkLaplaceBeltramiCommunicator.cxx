// SPDX-License-Identifier: BSD-3-Clause
// The ranks of a distributed request deciding together whether they can go on
// (vtkLaplaceBeltramiCommunicator.h): the held errors, the one reduction of a status, the
// comparison of a description across the ranks and the test-only fault hook.
#include "vtkLaplaceBeltramiCommunicator.h"

#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiPiece.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkInformationVector.h"
#include "vtkMPIController.h"
#include "vtkNew.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
namespace
{
thread_local std::unique_ptr<Communicator>* CurrentSlot = nullptr;

// The longest message sent from the failing rank to the others (a longer one is cut).
constexpr int MessageSize = 1024;

// The text of a held error: VTK's "ERROR: In <file>, line <n>\n<object> (<address>): <text>\n\n"
// without the location and the object (which differ between ranks).
std::string Text(const char* raw)
{
  std::string text = raw ? raw : "";
  if (text.compare(0, 7, "ERROR: ") == 0 && text.find('\n') != std::string::npos)
  {
    text = text.substr(text.find('\n') + 1);
  }
  const std::size_t object = text.find("): ");
  if (object != std::string::npos && text.find('(') < object)
  {
    text = text.substr(object + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '.' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

// `text` without the request's own prefix `what`, which rank 0 prints again.
std::string Unprefixed(std::string text, const char* what)
{
  const std::string prefix = std::string(what ? what : "") + ": ";
  if (prefix.size() > 2 && text.compare(0, prefix.size(), prefix) == 0)
  {
    text = text.substr(prefix.size());
  }
  return text;
}

// FNV-1a, 64 bits: the same text gives the same hash on every rank.
std::uint64_t Hash(const std::string& text)
{
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text)
  {
    h = (h ^ c) * 1099511628211ull;
  }
  return h;
}
}

Communicator::Communicator(vtkAlgorithm* self, vtkMPIController* controller)
  : Self(self)
  , Controller(controller)
{
  this->Rank = controller->GetLocalProcessId();
  this->Size = controller->GetNumberOfProcesses();
  this->Observer = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Observer->SetCallback(&Communicator::Hold);
  this->Observer->SetClientData(this);
  // Before any other observer (a test's error observer): the error is held, not passed on.
  this->Tag = self->AddObserver(vtkCommand::ErrorEvent, this->Observer, 1000.0f);
}

Communicator::~Communicator()
{
  this->Self->RemoveObserver(this->Tag);
  if (!this->Held.empty())
  {
    // Raised after the last decision of the ranks: printed by its own rank.
    vtkErrorWithObjectMacro(this->Self, << this->Held << ".");
  }
}

void Communicator::Hold(vtkObject*, unsigned long, void* client, void* call)
{
  auto* self = static_cast<Communicator*>(client);
  self->Held = Text(static_cast<const char*>(call));
  self->Observer->SetAbortFlag(1);
}

void Communicator::Print(const std::string& message)
{
  this->Self->RemoveObserver(this->Tag);
  vtkErrorWithObjectMacro(this->Self, << message);
  this->Tag = this->Self->AddObserver(vtkCommand::ErrorEvent, this->Observer, 1000.0f);
}

bool Communicator::Fault(const char* stage) const
{
  // Test only (see the header): LAPLACEBELTRAMI_TEST_FAULT=<rank>:<stage>.
  const char* fault = std::getenv("LAPLACEBELTRAMI_TEST_FAULT");
  const char* colon = fault ? std::strchr(fault, ':') : nullptr;
  return colon && std::atoi(fault) == this->Rank && std::strcmp(colon + 1, stage) == 0;
}

bool Communicator::Proceed(const char* what, const char* stage, bool ok, const std::string& why)
{
  std::string message = why;
  if (this->Fault(stage))
  {
    ok = false;
    message = std::string("a test fault injected at stage '") + stage +
      "' (LAPLACEBELTRAMI_TEST_FAULT)";
  }
  // The lowest failed rank, and whether every rank failed (the same decision made by all, e.g.
  // settings that no rank can run with): one reduction.
  const int mine[2] = { ok ? this->Size : this->Rank, ok ? 0 : 1 };
  int reduced[2] = { this->Size, 0 };
  this->Controller->AllReduce(mine, reduced, 2, vtkCommunicator::MIN_OP);
  const int first = reduced[0];
  if (first >= this->Size)
  {
    return true;
  }
  // The failing rank's message to every rank (rank 0 prints it).
  char text[MessageSize] = { 0 };
  if (this->Rank == first)
  {
    const std::string own = Unprefixed(message.empty() ? this->Held : message, what);
    std::strncpy(text, own.empty() ? "no message (errors were not displayed)" : own.c_str(),
      MessageSize - 1);
  }
  this->Controller->Broadcast(text, MessageSize, first);
  this->Held.clear(); // reported, by the decision that ends the request on every rank
  this->EndedFlag = true;
  if (this->Rank == 0)
  {
    const std::string ranks = std::to_string(this->Size);
    const std::string who = reduced[1]
      ? " on all " + ranks + " processes ("
      : ": process " + std::to_string(first) + " of " + ranks + " failed (";
    this->Print(what + who + stage + "): " + text + ".");
  }
  return false;
}

bool Communicator::Same(const char* what, const char* stage, const char* kind,
  const std::string& description, bool takesPart)
{
  const long long mine[2] = { takesPart ? 1 : 0, static_cast<long long>(Hash(description)) };
  std::vector<long long> all(2 * static_cast<std::size_t>(this->Size), 0);
  this->Controller->AllGather(mine, all.data(), 2);
  int reference = 0;
  while (reference < this->Size && !all[2 * reference])
  {
    ++reference;
  }
  const bool same = !takesPart || reference >= this->Size || all[2 * reference + 1] == mine[1];
  const std::string why = same ? std::string()
                               : std::string("its ") + kind + " (" + description +
      ") differ from those of process " + std::to_string(reference);
  return this->Proceed(what, stage, same, why);
}

Communicator* Communicator::Current()
{
  return CurrentSlot ? CurrentSlot->get() : nullptr;
}

Communicator::Scope::Scope(std::unique_ptr<Communicator>& slot)
  : Saved(CurrentSlot)
{
  CurrentSlot = &slot;
}

Communicator::Scope::~Scope()
{
  CurrentSlot = this->Saved;
}

Communicator* Communicator::Open(vtkAlgorithm* self, vtkMPIController* controller)
{
  if (!CurrentSlot)
  {
    return nullptr;
  }
  if (!*CurrentSlot)
  {
    *CurrentSlot = std::make_unique<Communicator>(self, controller);
  }
  return CurrentSlot->get();
}

int Local(vtkAlgorithm* self, const char* what, const std::function<int()>& step)
{
  vtkNew<vtkInformationVector> noOutputs; // the request's outputs are emptied at its end
  const Communicator* ranks = Communicator::Current();
  return vtkLaplaceBeltramiInternals::Guard(self, what, noOutputs,
    [&]() -> int
    {
      if (ranks && ranks->Fault("exception"))
      {
        throw std::bad_alloc(); // the test-only hook's stage "exception": the machine's memory
      }
      return step();
    });
}

bool Proceed(vtkAlgorithm* self, const char* what, const char* stage, bool ok,
  const std::string& why)
{
  if (Communicator* ranks = Communicator::Current())
  {
    return ranks->Proceed(what, stage, ok, why);
  }
  vtkMPIController* controller = Controller();
  if (!controller)
  {
    return ok;
  }
  Communicator once(self, controller);
  return once.Proceed(what, stage, ok, why);
}
}
}

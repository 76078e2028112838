#include "MessageCollector.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

namespace
{
void collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<MessageCollector*>(clientData);
  (event == vtkCommand::ErrorEvent ? self->errors : self->warnings)
    .push_back(MessageCollector::strip(static_cast<const char*>(callData)));
}
}

void MessageCollector::watch(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(&collect);
  command->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, command);
  object->AddObserver(vtkCommand::WarningEvent, command);
}

void MessageCollector::watchErrors(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(&collect);
  command->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, command);
}

bool MessageCollector::warned(const std::string& text) const
{
  for (const auto& warning : this->warnings)
    if (warning.find(text) != std::string::npos)
      return true;
  return false;
}

std::string MessageCollector::strip(const char* text)
{
  std::string s = text ? text : "";
  const size_t marker = s.find("): ");
  if (marker != std::string::npos)
    s = s.substr(marker + 3);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s;
}

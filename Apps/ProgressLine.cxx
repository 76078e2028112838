#include "ProgressLine.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace
{
struct Watched
{
  ProgressLine* line;
  std::string stage;
};

void onEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData)
{
  auto* watched = static_cast<Watched*>(clientData);
  auto* algorithm = static_cast<vtkAlgorithm*>(caller);
  if (event == vtkCommand::ProgressEvent)
  {
    const double fraction = *static_cast<double*>(callData);
    // 1.0 is shown at EndEvent, once.
    if (fraction < 1.0)
      watched->line->show(watched->stage, fraction, algorithm->GetProgressText() ? algorithm->GetProgressText() : "");
  }
  else if (event == vtkCommand::EndEvent)
  {
    // Where the run ended (below 100% when it failed or was cancelled), and the newline.
    watched->line->show(watched->stage, algorithm->GetProgress());
    watched->line->end();
  }
}

void deleteWatched(void* clientData)
{
  delete static_cast<Watched*>(clientData);
}
}

ProgressLine::ProgressLine()
  : Enabled(isatty(STDERR_FILENO) == 1)
{
}

ProgressLine::ProgressLine(bool enabled)
  : Enabled(enabled)
{
}

void ProgressLine::watch(vtkAlgorithm* algorithm, const std::string& stage)
{
  if (!this->Enabled || !algorithm)
    return;
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(&onEvent);
  command->SetClientData(new Watched{ this, stage });
  command->SetClientDataDeleteCallback(&deleteWatched);
  algorithm->AddObserver(vtkCommand::ProgressEvent, command);
  algorithm->AddObserver(vtkCommand::EndEvent, command);
}

void ProgressLine::end()
{
  if (this->Enabled && this->Open)
  {
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  this->Open = false;
}

void ProgressLine::show(const std::string& stage, double fraction, const std::string& detail)
{
  if (!this->Enabled)
    return;
  const int percent = int(100.0 * std::clamp(fraction, 0.0, 1.0));
  if (this->Open && stage == this->LastStage && percent == this->LastPercent && detail == this->LastDetail)
    return;
  if (this->Open && stage != this->LastStage)
    std::fputc('\n', stderr);
  // \r and "erase to the end of the line" rewrite the line in place.
  std::fprintf(stderr, "\rharmonic-transfer: %-16s %3d%%  %s\033[K", stage.c_str(), percent, detail.c_str());
  this->LastStage = stage;
  this->LastPercent = percent;
  this->LastDetail = detail;
  this->Open = fraction < 1.0;
  if (!this->Open)
    std::fputc('\n', stderr);
  std::fflush(stderr);
}

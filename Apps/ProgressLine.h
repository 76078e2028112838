// The CLI's progress display: one line per stage on stderr, rewritten in place while the
// stage runs ("harmonic-transfer: tetrahedralize  40%  TetGen") and ended by a newline when
// it finishes. Only when stderr is a terminal: in logs, pipes and files nothing is written.
#pragma once

#include <string>

class vtkAlgorithm;

class ProgressLine
{
public:
  // Enabled when stderr is a terminal.
  ProgressLine();
  explicit ProgressLine(bool enabled);
  bool enabled() const { return this->Enabled; }

  // Shows the progress of every run of algorithm under the name stage.
  void watch(vtkAlgorithm* algorithm, const std::string& stage);

  // Manual updates for loops that are not one filter run; fraction 1 ends the line.
  void show(const std::string& stage, double fraction, const std::string& detail = "");
  // Ends the current line, if any, with a newline.
  void end();

private:
  bool Enabled;
  int LastPercent = -1;
  std::string LastStage, LastDetail;
  bool Open = false;
};

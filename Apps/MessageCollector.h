// The errors and warnings VTK filters raise, collected as one-line messages: the CLI and
// its pipeline driver report them themselves (main turns VTK's output window off).
#pragma once

#include <string>
#include <vector>

class vtkObject;

struct MessageCollector
{
  std::vector<std::string> errors, warnings; // in the order raised, each stripped

  // Collects object's ErrorEvent and WarningEvent from now on. The collector must outlive
  // the object's updates.
  void watch(vtkObject* object);
  // Collects its ErrorEvent only; its warnings go where VTK sends them.
  void watchErrors(vtkObject* object);
  // Whether a warning contains text.
  bool warned(const std::string& text) const;
  // A message without VTK's "ERROR: In file, line N / vtkClass (0x...): " prefix and its
  // trailing new lines and blanks.
  static std::string strip(const char* text);
};

// The commands of harmonic-transfer, a file each (ParameterizeCommand.cxx,
// TransferCommand.cxx, BenchCommand.cxx; main in harmonic-transfer.cxx). Each takes main's
// arguments (argv[1] is the command's name) and returns the process's exit status.
#pragma once

#include <string>

class CommandLine;
struct ParameterizeOptions;

int parameterizeCommand(int argc, char** argv);
int transferCommand(int argc, char** argv);
int benchCommand(int argc, char** argv);

// The usage text of all commands.
extern const char* const kUsage;

// Prints "harmonic-transfer: error: " and message to stderr; returns 1, the exit status.
int fail(const std::string& message);

// --<prefix>frame and --<prefix>frame-rotation (parameterize's, and transfer's per shape)
// into options.frame and frameRotation; without them the frame of fallback is kept. False
// with error set on a bad value.
bool parseFrame(const CommandLine& args, const std::string& prefix,
  const ParameterizeOptions& fallback, ParameterizeOptions& options, std::string& error);

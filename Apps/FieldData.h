// The figures the filters leave in field data, read for report.json: absent arrays and
// components read as 0 (numbers) or "" (text).
#pragma once

#include <string>
#include <vector>

class vtkFieldData;

// Value `component` of the array counted over all its tuples (tuple component /
// components, component component % components).
double fieldNumber(vtkFieldData* fields, const char* name, int component = 0);
// The first `count` values, counted as for fieldNumber.
std::vector<double> fieldNumbers(vtkFieldData* fields, const char* name, int count);
// The first value of a string or numeric array as text.
std::string fieldText(vtkFieldData* fields, const char* name);

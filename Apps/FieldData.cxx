#include "FieldData.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkVariant.h"

double fieldNumber(vtkFieldData* fields, const char* name, int component)
{
  vtkDataArray* a = fields->GetArray(name);
  return a && a->GetNumberOfValues() > component
    ? a->GetComponent(component / a->GetNumberOfComponents(), component % a->GetNumberOfComponents())
    : 0.0;
}

std::vector<double> fieldNumbers(vtkFieldData* fields, const char* name, int count)
{
  std::vector<double> values(size_t(count), 0.0);
  for (int k = 0; k < count; ++k)
    values[size_t(k)] = fieldNumber(fields, name, k);
  return values;
}

std::string fieldText(vtkFieldData* fields, const char* name)
{
  vtkAbstractArray* a = fields->GetAbstractArray(name);
  return a && a->GetNumberOfValues() > 0 ? a->GetVariantValue(0).ToString() : std::string();
}

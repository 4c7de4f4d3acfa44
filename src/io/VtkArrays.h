#pragma once
// Arrays of a frame (io only): one named scalar or 3-vector per particle or per fiber,
// filled from a getter, and the frame's field data: its time (TimeValue, ParaView's
// convention), the unit of each array ("<array>_unit", SI, "1" for a pure number) and
// other named strings. Every writer states the unit of every array it writes.
#include <cstddef>
#include <string>
#include <vector>

#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

namespace fibermps {

// A string array of the field data (one value per entry).
inline void addFieldText(vtkFieldData* field, const std::string& name, const std::vector<std::string>& values) {
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) array->SetValue(static_cast<vtkIdType>(k), values[k]);
  field->AddArray(array);
}

// TimeValue (s), with its unit.
inline void addTimeValue(vtkFieldData* field, double time) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("TimeValue");
  array->SetNumberOfTuples(1);
  array->SetValue(0, time);
  field->AddArray(array);
  addFieldText(field, "TimeValue_unit", {"s"});
}

template <class Array, class Get>
void addScalarArray(vtkDataSetAttributes* target, vtkFieldData* field, const char* name, const char* unit,
                    std::size_t n, Get get) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) array->SetValue(static_cast<vtkIdType>(i), get(i));
  target->AddArray(array);
  addFieldText(field, std::string(name) + "_unit", {unit});
}

// A vector in the plane, written with 3 components so that ParaView's glyphs take it.
template <class Get>
void addVectorArray(vtkDataSetAttributes* target, vtkFieldData* field, const char* name, const char* unit,
                    std::size_t n, Get get) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = get(i);
    array->SetTuple3(static_cast<vtkIdType>(i), v.x(), v.y(), 0.0);
  }
  target->AddArray(array);
  addFieldText(field, std::string(name) + "_unit", {unit});
}

}  // namespace fibermps

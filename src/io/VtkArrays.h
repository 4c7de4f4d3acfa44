#pragma once
// One named scalar array per particle or per fiber, filled from a getter (io only).
#include <cstddef>

#include <vtkDataSetAttributes.h>
#include <vtkSmartPointer.h>

namespace fibermps {

template <class Array, class Get>
void addScalarArray(vtkDataSetAttributes* target, const char* name, std::size_t n, Get get) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) array->SetValue(static_cast<vtkIdType>(i), get(i));
  target->AddArray(array);
}

}  // namespace fibermps

#include "lumenLabelMap.h"

#include "lumenCancelled.h"
#include "lumenError.h"
#include "lumenVTKMessageCapture.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeFileWriter.h"
#include "lumenVolumeLoader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>
#include <sstream>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Triple(const double* v)
{
  std::ostringstream os;
  os.precision(9);
  os << v[0] << "," << v[1] << "," << v[2];
  return os.str();
}

template <typename T, typename Out>
void CopyLabels(const T* in, vtkIdType n, Out* out)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    out[i] = static_cast<Out>(in[i]);
  }
}

template <typename T>
void LabelRange(const T* in, vtkIdType n, double range[2])
{
  double lo = 0.0, hi = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(in[i]);
    lo = i == 0 ? v : std::min(lo, v);
    hi = i == 0 ? v : std::max(hi, v);
  }
  range[0] = lo;
  range[1] = hi;
}

// index → physical: p = origin + D · diag(spacing) · (ijk + extent start), as a 3x4 matrix.
void IndexToPhysical(vtkImageData* image, double m[3][4])
{
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  const int* e = image->GetExtent();
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    m[r][3] = o[r];
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = d->GetElement(r, c) * s[c];
      m[r][3] += m[r][c] * e[2 * c];
    }
  }
}

template <typename T>
void Resample(const T* in, const int inDims[3], const double q0[3], const double step[3][3],
  const int outDims[3], T* out)
{
  vtkSMPTools::For(0, outDims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (vtkIdType k = k0; k < k1; ++k)
      {
        for (int j = 0; j < outDims[1]; ++j)
        {
          for (int i = 0; i < outDims[0]; ++i)
          {
            int n[3];
            bool inside = true;
            for (int a = 0; a < 3; ++a)
            {
              const double q =
                q0[a] + i * step[0][a] + j * step[1][a] + static_cast<double>(k) * step[2][a];
              // Compared as doubles: a far-away q would not fit an int.
              const double nearest = std::floor(q + 0.5);
              inside = inside && nearest >= 0.0 && nearest < inDims[a];
              n[a] = inside ? static_cast<int>(nearest) : 0;
            }
            const vtkIdType at = (k * outDims[1] + j) * static_cast<vtkIdType>(outDims[0]) + i;
            out[at] = inside
              ? in[(static_cast<vtkIdType>(n[2]) * inDims[1] + n[1]) * inDims[0] + n[0]]
              : T(0);
          }
        }
      }
    });
}
}

std::string lumen::CompareGrids(vtkImageData* labels, vtkImageData* image)
{
  std::string differences;
  auto add = [&](const std::string& what)
  { differences += (differences.empty() ? "" : "; ") + what; };
  int a[3], b[3];
  labels->GetDimensions(a);
  image->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
  {
    add("dimensions " + std::to_string(a[0]) + "x" + std::to_string(a[1]) + "x" +
      std::to_string(a[2]) + " vs the image's " + std::to_string(b[0]) + "x" +
      std::to_string(b[1]) + "x" + std::to_string(b[2]));
  }
  const double* sa = labels->GetSpacing();
  const double* sb = image->GetSpacing();
  bool spacing = true;
  for (int i = 0; i < 3; ++i)
  {
    spacing =
      spacing && std::abs(sa[i] - sb[i]) <= 1e-4 * std::max(std::abs(sa[i]), std::abs(sb[i]));
  }
  if (!spacing)
  {
    add("spacing " + Triple(sa) + " vs " + Triple(sb));
  }
  // Origins compared at the first voxel of each extent.
  double pa[3], pb[3];
  const int* ea = labels->GetExtent();
  const int* eb = image->GetExtent();
  labels->TransformIndexToPhysicalPoint(ea[0], ea[2], ea[4], pa);
  image->TransformIndexToPhysicalPoint(eb[0], eb[2], eb[4], pb);
  const double tolerance = 1e-3 * std::min({ std::abs(sb[0]), std::abs(sb[1]), std::abs(sb[2]) });
  if (std::abs(pa[0] - pb[0]) > tolerance || std::abs(pa[1] - pb[1]) > tolerance ||
    std::abs(pa[2] - pb[2]) > tolerance)
  {
    add("origin " + Triple(pa) + " vs " + Triple(pb));
  }
  bool direction = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction = direction &&
        std::abs(labels->GetDirectionMatrix()->GetElement(r, c) -
          image->GetDirectionMatrix()->GetElement(r, c)) <= 1e-5;
    }
  }
  if (!direction)
  {
    add("direction " + Triple(labels->GetDirectionMatrix()->GetData()) + ",... vs " +
      Triple(image->GetDirectionMatrix()->GetData()) + ",...");
  }
  return differences;
}

vtkSmartPointer<vtkImageData> lumen::ResampleLabelsNearest(
  vtkImageData* labels, vtkImageData* image)
{
  double from[3][4], to[3][4];
  IndexToPhysical(image, from);
  IndexToPhysical(labels, to);
  // physical → label index: the inverse of `to` (with the extent start folded in).
  double jacobian[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      jacobian[r][c] = to[r][c];
    }
  }
  // vtkMatrix3x3::Invert leaves its output untouched for a singular matrix: refuse those first.
  const double det = vtkMatrix3x3::Determinant(&jacobian[0][0]);
  double scale = 1.0;
  for (int c = 0; c < 3; ++c)
  {
    scale *= std::sqrt(jacobian[0][c] * jacobian[0][c] + jacobian[1][c] * jacobian[1][c] +
      jacobian[2][c] * jacobian[2][c]);
  }
  if (!std::isfinite(det) || !(std::abs(det) > 1e-9 * scale))
  {
    throw lumen::Error("the label map's voxel axes are singular (zero spacing or a degenerate "
                       "direction matrix), so labels cannot be resampled");
  }
  vtkMatrix3x3::Invert(&jacobian[0][0], &inverse[0][0]);
  // q(ijk) = inverse · (from · ijk + from_t − to_t) = q0 + Σ ijk[c] · step[c].
  double q0[3], step[3][3];
  for (int r = 0; r < 3; ++r)
  {
    q0[r] = 0.0;
    for (int x = 0; x < 3; ++x)
    {
      q0[r] += inverse[r][x] * (from[x][3] - to[x][3]);
    }
    for (int c = 0; c < 3; ++c)
    {
      step[c][r] = 0.0;
      for (int x = 0; x < 3; ++x)
      {
        step[c][r] += inverse[r][x] * from[x][c];
      }
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    const bool finite = std::isfinite(q0[r]) && std::isfinite(step[0][r]) &&
      std::isfinite(step[1][r]) && std::isfinite(step[2][r]);
    if (!finite)
    {
      throw lumen::Error("the image's or the label map's geometry is not finite, so labels "
                         "cannot be resampled");
    }
  }
  int inDims[3], outDims[3];
  labels->GetDimensions(inDims);
  image->GetDimensions(outDims);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(image);
  out->AllocateScalars(labels->GetScalarType(), 1);
  switch (labels->GetScalarType())
  {
    vtkTemplateMacro(Resample(static_cast<const VTK_TT*>(labels->GetScalarPointer()), inDims, q0,
      step, outDims, static_cast<VTK_TT*>(out->GetScalarPointer())));
  }
  return out;
}

vtkSmartPointer<vtkImageData> lumen::PrepareLabelMap(vtkImageData* labels, vtkImageData* image,
  const LabelMapOptions& options, const std::string& source)
{
  vtkDataArray* scalars = labels ? labels->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    throw lumen::Error("label map " + source + ": no voxels");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    throw lumen::Error("label map " + source + ": " +
      std::to_string(scalars->GetNumberOfComponents()) + " components per voxel; labels have one");
  }
  const int type = scalars->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    throw lumen::Error("label map " + source + ": voxels are " + scalars->GetDataTypeAsString() +
      "; labels must be integers (uint8 or uint16)");
  }
  auto prepared = vtkSmartPointer<vtkImageData>::New();
  if (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT)
  {
    prepared->ShallowCopy(labels);
  }
  else
  {
    double range[2] = { 0.0, 0.0 };
    const vtkIdType n = scalars->GetNumberOfTuples();
    switch (type)
    {
      vtkTemplateMacro(
        LabelRange(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), n, range));
      default:
        throw lumen::Error(
          "label map " + source + ": unsupported voxel type " + scalars->GetDataTypeAsString());
    }
    if (range[0] < 0.0 || range[1] > 65535.0)
    {
      std::ostringstream os;
      os << "label map " << source << ": labels span [" << range[0] << ", " << range[1]
         << "]; they must lie in 0..65535";
      throw lumen::Error(os.str());
    }
    prepared->CopyStructure(labels);
    const bool narrow = range[1] <= 255.0;
    prepared->AllocateScalars(narrow ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT, 1);
    void* out = prepared->GetScalarPointer();
    switch (type)
    {
      vtkTemplateMacro(narrow ? CopyLabels(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
                                  n, static_cast<std::uint8_t*>(out))
                              : CopyLabels(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
                                  n, static_cast<std::uint16_t*>(out)));
    }
  }
  const std::string differences = CompareGrids(prepared, image);
  if (differences.empty())
  {
    return prepared;
  }
  if (!options.Resample)
  {
    throw lumen::Error("label map " + source + ": its grid differs from the image's: " +
      differences + " (ask for nearest-label resampling to use it anyway)");
  }
  try
  {
    return ResampleLabelsNearest(prepared, image);
  }
  catch (const lumen::Error& e)
  {
    throw lumen::Error("label map " + source + ": " + e.what());
  }
}

vtkSmartPointer<vtkImageData> lumen::ReadLabelMap(const std::string& path, vtkImageData* image,
  const LabelMapOptions& options, std::vector<std::string>* warnings)
{
  // The reader's errors name the file ("PATH: reason"); they become the label map's, so that a
  // label file's problem is never mistaken for the volume's.
  LoadedVolume file;
  try
  {
    file = LoadVolumeFile(path);
  }
  catch (const lumen::Cancelled&)
  {
    throw;
  }
  catch (const lumen::Error& e)
  {
    const std::string what = e.what();
    const std::string prefix = path + ": ";
    throw lumen::Error("label map " + path + ": " +
      (what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what));
  }
  catch (const std::bad_alloc&)
  {
    throw lumen::Error("label map " + path + ": out of memory while reading it");
  }
  if (warnings)
  {
    warnings->insert(warnings->end(), file.Warnings.begin(), file.Warnings.end());
  }
  return PrepareLabelMap(file.Image, image, options, path);
}

void lumen::WriteLabelMap(vtkImageData* labels, const std::string& path)
{
  const int type = labels ? labels->GetScalarType() : VTK_VOID;
  if (!labels || (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT) ||
    labels->GetNumberOfScalarComponents() != 1)
  {
    throw lumen::Error(
      "label map " + path + ": only one-component uint8 or uint16 labels are written");
  }
  if (!EndsWith(path, ".nii") && !EndsWith(path, ".nii.gz"))
  {
    WriteVolumeFile(labels, path);
    return;
  }
  // NIfTI: data coordinates are index · spacing (origin 0); the qform maps them to RAS, which is
  // diag(−1, −1, 1) times Lumen's LPS.
  double m[3][4];
  IndexToPhysical(labels, m);
  vtkNew<vtkMatrix4x4> qform;
  const double* s = labels->GetSpacing();
  for (int r = 0; r < 3; ++r)
  {
    const double flip = r < 2 ? -1.0 : 1.0;
    for (int c = 0; c < 3; ++c)
    {
      qform->SetElement(r, c, flip * m[r][c] / s[c]);
    }
    qform->SetElement(r, 3, flip * m[r][3]);
  }
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->ShallowCopy(labels);
  int dims[3];
  labels->GetDimensions(dims);
  data->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
  data->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkMatrix3x3> identity;
  data->SetDirectionMatrix(identity);
  VTKMessageCapture capture;
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->SetQFormMatrix(qform);
  writer->SetSFormMatrix(qform);
  writer->Write();
  capture.ThrowIfError("label map " + path);
  if (writer->GetErrorCode() != 0)
  {
    throw lumen::Error("label map " + path + ": cannot write the file");
  }
}

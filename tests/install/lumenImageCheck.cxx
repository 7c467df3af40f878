// lumenImageCheck FILE.png MIN MAX: exits 0 when the image reads and the fraction of its pixels
// brighter than 10 % in some channel is within [MIN, MAX] (not empty, not black, not flooded);
// prints the fraction. The installed-package test checks the example's image with it.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "Usage: lumenImageCheck FILE.png MIN MAX\n";
    return 2;
  }
  const double low = std::atof(argv[2]);
  const double high = std::atof(argv[3]);
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(argv[1]))
  {
    std::cerr << "lumenImageCheck: " << argv[1] << " is not a PNG file\n";
    return 1;
  }
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  const int* dims = image->GetDimensions();
  const int channels = image->GetNumberOfScalarComponents();
  const long long pixels = static_cast<long long>(dims[0]) * dims[1] * dims[2];
  if (pixels == 0 || image->GetScalarType() != VTK_UNSIGNED_CHAR || channels < 3)
  {
    std::cerr << "lumenImageCheck: " << argv[1] << " is empty or not 8-bit RGB\n";
    return 1;
  }
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  long long lit = 0;
  for (long long i = 0; i < pixels; ++i)
  {
    const unsigned char* px = p + i * channels;
    lit += std::max({ px[0], px[1], px[2] }) > 25 ? 1 : 0;
  }
  const double fraction = static_cast<double>(lit) / static_cast<double>(pixels);
  std::cout << argv[1] << ": " << dims[0] << "x" << dims[1] << ", lit fraction " << fraction
            << "\n";
  if (fraction < low || fraction > high)
  {
    std::cerr << "lumenImageCheck: lit fraction " << fraction << " outside [" << low << ", " << high
              << "]\n";
    return 1;
  }
  return 0;
}

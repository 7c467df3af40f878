#include "lumenBallError.h"

#include <algorithm>
#include <cmath>

lumen::test::BallError lumen::test::MeasureBall(int width, int height,
  const std::function<double(int, int)>& opacity, double pixelsPerVoxel, double radius,
  double alpha, double band)
{
  double edge = 0.0, disk = 0.0;
  int edgeCount = 0, diskCount = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = (i + 0.5 - width / 2.0) / pixelsPerVoxel;
      const double y = (j + 0.5 - height / 2.0) / pixelsPerVoxel;
      const double r = std::sqrt(x * x + y * y);
      if (r > radius + band)
      {
        continue;
      }
      const double chord = r < radius ? 2.0 * std::sqrt(radius * radius - r * r) : 0.0;
      const double e = opacity(i, j) - (1.0 - std::pow(1.0 - alpha, chord));
      disk += e * e;
      ++diskCount;
      if (std::abs(r - radius) <= band)
      {
        edge += e * e;
        ++edgeCount;
      }
    }
  }
  return { std::sqrt(edge / std::max(edgeCount, 1)), std::sqrt(disk / std::max(diskCount, 1)) };
}

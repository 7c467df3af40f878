#ifndef lumenSeedMarkers_h
#define lumenSeedMarkers_h

#include "lumenLabelEditModel.h"

#include <vtkNew.h>

#include <array>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkPolyData;

/**
 * The seeds of the segmentation tools drawn in one MPR view: a square marker of 9 pixels at
 * each seed within half a slice spacing of the view's plane, in the colour of the seed's
 * segment, just in front of the slice (as lumenSliceCursor's lines).
 */
class lumenSeedMarkers
{
public:
  lumenSeedMarkers();
  ~lumenSeedMarkers();
  lumenSeedMarkers(const lumenSeedMarkers&) = delete;
  lumenSeedMarkers& operator=(const lumenSeedMarkers&) = delete;

  /** The seeds to draw and their segments' colours (white for an id the table lacks). */
  void SetSeeds(const std::vector<lumen::EditSeed>& seeds, const lumen::SegmentTable& table);

  /**
   * Keeps the seeds within `halfThickness` mm of the plane through `cursor` with `normal`.
   */
  void Update(const std::array<double, 3>& cursor, const std::array<double, 3>& normal,
    double halfThickness, vtkCamera* camera);

  vtkActor* GetActor() const;

private:
  std::vector<lumen::EditSeed> Seeds;
  std::vector<std::array<double, 3>> Colors;
  vtkNew<vtkPolyData> Points;
  vtkNew<vtkActor> Actor;
};

#endif

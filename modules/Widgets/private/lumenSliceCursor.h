#ifndef lumenSliceCursor_h
#define lumenSliceCursor_h

#include <vtkNew.h>

#include <array>

class vtkActor;
class vtkCamera;
class vtkLineSource;

/**
 * The linked cursor drawn in one MPR view: two lines through the cursor point along the plane's
 * in-plane axes, across the image bounds. They lie just in front of the slice, towards the
 * camera, so that the slice never hides them; with a parallel projection this does not move
 * them on screen.
 */
class lumenSliceCursor
{
public:
  lumenSliceCursor();
  ~lumenSliceCursor();
  lumenSliceCursor(const lumenSliceCursor&) = delete;
  lumenSliceCursor& operator=(const lumenSliceCursor&) = delete;

  /** Places the lines through `cursor` in the plane of `normal`, within `bounds`. */
  void Update(const std::array<double, 3>& cursor, const std::array<double, 3>& normal,
    const double bounds[6], vtkCamera* camera);

  vtkActor* GetActor() const;

private:
  vtkNew<vtkLineSource> Lines[2];
  vtkNew<vtkActor> Actor;
};

#endif

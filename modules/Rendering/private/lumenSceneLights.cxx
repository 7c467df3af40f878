#include "lumenSceneLights.h"

#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMath.h>
#include <vtkRenderer.h>

std::size_t lumen::CollectLights(
  vtkRenderer* renderer, std::size_t maximum, std::vector<ShadingLight>& out)
{
  out.clear();
  std::size_t on = 0;
  vtkLightCollection* lights = renderer->GetLights();
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    if (!light->GetSwitch() || light->GetIntensity() <= 0.0)
    {
      continue;
    }
    ShadingLight l;
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    for (int a = 0; a < 3; ++a)
    {
      l.Direction[a] = position[a] - focal[a];
      l.Diffuse[a] = light->GetIntensity() * light->GetDiffuseColor()[a];
      l.Specular[a] = light->GetIntensity() * light->GetSpecularColor()[a];
    }
    if (vtkMath::Normalize(l.Direction) > 0.0)
    {
      ++on;
      if (out.size() < maximum)
      {
        out.push_back(l);
      }
    }
  }
  if (on == 0 && lights->GetNumberOfItems() == 0)
  {
    ShadingLight l;
    double position[3], focal[3];
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    for (int a = 0; a < 3; ++a)
    {
      l.Direction[a] = position[a] - focal[a];
      l.Diffuse[a] = l.Specular[a] = 1.0;
    }
    vtkMath::Normalize(l.Direction);
    out.push_back(l);
    on = 1;
  }
  return on;
}

// lumen: the volume-visualization workstation window (modules/Widgets/README.md).
#include "lumenError.h"
#include "lumenMainArguments.h"
#include "lumenMainWindow.h"

#include <QApplication>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <iostream>
#include <string>
#include <vector>

namespace
{
void SaveScreenshotAndExit(lumenMainWindow& window, const QString& path)
{
  if (!window.GrabWindow().save(path, "PNG"))
  {
    std::cerr << "lumen: " << path.toStdString() << ": cannot write the screenshot\n";
    QApplication::exit(1);
    return;
  }
  std::cout << "wrote " << path.toStdString() << "\n";
  QApplication::exit(0);
}

// A volume named on the command line that cannot be loaded ends the program, as a bad file
// given to any command does; with --screenshot, a loaded one is saved and ends it too.
void FinishCommandLineLoad(
  lumenMainWindow& window, const QString& screenshot, bool ok, const QString& error)
{
  if (!ok)
  {
    std::cerr << "lumen: " << error.toStdString() << "\n";
    QApplication::exit(1);
    return;
  }
  if (!screenshot.isEmpty())
  {
    // Queued, so that the views have shown the new volume once before they are grabbed.
    QTimer::singleShot(
      0, &window, [&window, screenshot] { SaveScreenshotAndExit(window, screenshot); });
  }
}
}

int main(int argc, char* argv[])
{
  lumen::MainArguments arguments;
  try
  {
    arguments = lumen::ParseMainArguments(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const lumen::Error& e)
  {
    std::cerr << "lumen: " << e.what() << "\n";
    return 2;
  }
  if (arguments.Help)
  {
    std::cout << lumen::MainUsage();
    return 0;
  }

  // Must precede QApplication so that every OpenGL context gets what VTK needs.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setApplicationName("Lumen");

  lumenMainWindow window;
  if (!arguments.Mapper.empty())
  {
    try
    {
      window.SetMapper(QString::fromStdString(arguments.Mapper));
    }
    catch (const lumen::Error& e)
    {
      // A known name that cannot render the default scene (its preset) is not a usage error.
      std::cerr << "lumen: " << e.what() << "\n";
      return 1;
    }
  }
  const QString screenshot = QString::fromStdString(arguments.Screenshot);
  // Only the first load comes from the command line; later ones are the user's, from the menu.
  QMetaObject::Connection first;
  first = QObject::connect(&window, &lumenMainWindow::loadFinished, &window,
    [&window, &first, screenshot, &arguments](bool ok, const QString& error)
    {
      QObject::disconnect(first);
      QString failure = error;
      if (ok && !(arguments.Labels.empty() && arguments.Segments.empty()))
      {
        failure = window.LoadLabels(QString::fromStdString(arguments.Labels),
          QString::fromStdString(arguments.Segments), arguments.ResampleLabels);
        ok = failure.isEmpty();
      }
      FinishCommandLineLoad(window, screenshot, ok, failure);
    });
  window.show();
  window.LoadVolume(QString::fromStdString(arguments.Path), false);
  return QApplication::exec();
}

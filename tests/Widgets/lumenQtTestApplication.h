#ifndef lumenQtTestApplication_h
#define lumenQtTestApplication_h

#include <QApplication>

namespace lumen
{
namespace test
{
/** The process's QApplication for widget tests, created on first use (QT_QPA_PLATFORM picks
 * the platform; ctest sets offscreen). */
inline QApplication& QtApplication()
{
  static int argc = 1;
  static char name[] = "lumenWidgetsTests";
  static char* argv[] = { name, nullptr };
  static QApplication* app = qobject_cast<QApplication*>(QCoreApplication::instance())
    ? qobject_cast<QApplication*>(QCoreApplication::instance())
    : new QApplication(argc, argv);
  return *app;
}
}
}

#endif

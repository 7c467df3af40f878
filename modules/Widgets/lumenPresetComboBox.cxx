#include "lumenPresetComboBox.h"

#include "lumenPresetLibrary.h"

lumenPresetComboBox::lumenPresetComboBox(QWidget* parent)
  : QComboBox(parent)
{
  for (const auto& name : lumen::PresetLibrary().Names())
  {
    this->addItem(QString::fromStdString(name));
  }
  this->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  this->setToolTip(tr("Transfer-function preset of the 3D view"));
  // textActivated fires on user choice only, so programmatic selection never re-applies.
  connect(this, &QComboBox::textActivated, this, &lumenPresetComboBox::presetChosen);
}

bool lumenPresetComboBox::setCurrentPreset(const QString& name)
{
  const int index = this->findText(name);
  if (index < 0)
  {
    return false;
  }
  this->setCurrentIndex(index);
  return true;
}

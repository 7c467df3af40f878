#ifndef lumenPresetComboBox_h
#define lumenPresetComboBox_h

#include <QComboBox>

/**
 * Lists the shipped presets of lumen::PresetLibrary by name. Choosing one emits presetChosen;
 * the owner applies it and, when that fails, puts the selection back with setCurrentPreset.
 */
class lumenPresetComboBox : public QComboBox
{
  Q_OBJECT

public:
  explicit lumenPresetComboBox(QWidget* parent = nullptr);

  /** Selects a preset by name (presetChosen is not emitted); false when it is not listed. */
  bool setCurrentPreset(const QString& name);

signals:
  void presetChosen(const QString& name);
};

#endif

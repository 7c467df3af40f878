#ifndef lumenTransferFunctionEditor_h
#define lumenTransferFunctionEditor_h

#include "lumenPreset.h"
#include "lumenScalarHistogram.h"
#include "lumenTransferFunctionEditing.h"

#include <QWidget>

/**
 * A transfer-function editor over a histogram: the colour and opacity points of a
 * lumen::Preset, edited with the mouse through lumen::TransferFunctionEditing (which keeps
 * the function valid). Used for the volume's preset (lumenTransferFunctionPanel) and for each
 * segment's function (lumenSegmentPanel).
 *
 * - The upper area: the histogram (log(1 + count), grey) behind the opacity function, a
 *   polyline over filled columns in the function's colours, with square handles. Dragging a
 *   handle moves the point (value and alpha); a double-click on empty space adds a point there;
 *   a right-click on a handle, or Delete/Backspace with one selected, removes it (never below
 *   one point).
 * - The colour bar below: the colour function, with its points as handles. Dragging one moves
 *   it along the value axis; a double-click on one opens a colour dialog; a double-click on the
 *   bar elsewhere adds a point with the colour the function has there; right-click or Delete
 *   removes (never below one point).
 * - The value axis spans the histogram's range and the points' values (fixed while a drag
 *   lasts: set again by setPreset and setHistogram). The value (and alpha) under the cursor is
 *   written in the top row, as cursorText() returns it. A preset whose opacity comes from its
 *   2D transfer function or iso-contour says so there: its points here do not classify.
 *
 * - The gradient-opacity row at the bottom: the gradient-opacity points over the gradient
 *   magnitude (value per mm, from 0 to the gradient histogram's top or the last point), over
 *   the histogram of setGradientHistogram, edited as the opacity points are; removing the last
 *   one leaves no gradient modulation, and a double-click adds one back.
 *
 * Signals: changed() after every edit, with each mouse move of a drag (live); editFinished()
 * once per gesture (a drag's release when it moved, an add, a removal, a colour).
 */
class lumenTransferFunctionEditor : public QWidget
{
  Q_OBJECT

public:
  explicit lumenTransferFunctionEditor(QWidget* parent = nullptr);
  ~lumenTransferFunctionEditor() override;

  /** Shows this preset (no signal); the selection is kept while its index exists. */
  void setPreset(const lumen::Preset& preset);
  const lumen::Preset& preset() const { return this->Preset; }

  /** The histogram behind the opacity function (empty counts: none). */
  void setHistogram(const lumen::ScalarHistogram& histogram);
  const lumen::ScalarHistogram& histogram() const { return this->Histogram; }
  /** The gradient magnitudes' histogram behind the gradient-opacity row (and its axis). */
  void setGradientHistogram(const lumen::ScalarHistogram& histogram);

  /** The selected point: its curve and index, -1 when none. */
  lumen::TransferFunctionCurve selectedCurve() const { return this->SelectedCurve; }
  int selectedPoint() const { return this->Selected; }

  /** What a double-click on a colour handle does once the dialog returns a colour. */
  void setPointColor(std::size_t index, const QColor& color);

  /** The value axis, low and high end. */
  double axisLow() const { return this->Low; }
  double axisHigh() const { return this->High; }
  /** The gradient row's axis runs from 0 to this (value per mm). */
  double gradientAxisHigh() const { return this->GradientHigh; }
  /** Widget coordinates of a value and alpha, and back (for the tests and the paint code). */
  double xOfValue(double value) const;
  double valueOfX(double x) const;
  double yOfAlpha(double alpha) const;
  double alphaOfY(double y) const;
  /** The opacity area, the colour bar and the gradient row, in widget coordinates. */
  QRectF opacityArea() const;
  QRectF colorBar() const;
  QRectF gradientArea() const;
  /** The centre of an opacity, colour or gradient-opacity point's handle. */
  QPointF opacityHandle(std::size_t index) const;
  QPointF colorHandle(std::size_t index) const;
  QPointF gradientHandle(std::size_t index) const;
  /** The top row's text: the value (and alpha) under the cursor, or "". */
  QString cursorText() const { return this->CursorText; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

signals:
  void changed(const lumen::Preset& preset);
  void editFinished(const lumen::Preset& preset);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  struct Hit
  {
    lumen::TransferFunctionCurve Curve = lumen::TransferFunctionCurve::Opacity;
    int Index = -1;
  };
  Hit HitTest(const QPointF& position) const;
  void UpdateAxis();
  void UpdateCursorText(const QPointF& position);
  void Select(const Hit& hit);
  void RemoveSelected();
  void Edited(bool finished);
  void PaintHistogram(QPainter& painter, const QRectF& area) const;
  void PaintOpacity(QPainter& painter, const QRectF& area) const;
  void PaintColorBar(QPainter& painter, const QRectF& bar) const;
  void PaintAxis(QPainter& painter, const QRectF& area) const;
  void PaintGradient(QPainter& painter, const QRectF& area) const;
  /** Pixel <-> (curve value, alpha) in the area of an opacity-like curve. */
  QRectF AreaOf(lumen::TransferFunctionCurve curve) const;
  double CurveValueOfX(lumen::TransferFunctionCurve curve, double x) const;
  double CurveAlphaOfY(lumen::TransferFunctionCurve curve, double y) const;
  QPointF CurvePoint(lumen::TransferFunctionCurve curve, double value, double alpha) const;

  lumen::Preset Preset;
  lumen::ScalarHistogram Histogram;
  lumen::ScalarHistogram GradientHistogram;
  double Low = 0.0;
  double High = 1.0;
  double GradientHigh = 1.0;
  lumen::TransferFunctionCurve SelectedCurve = lumen::TransferFunctionCurve::Opacity;
  int Selected = -1;
  bool Dragging = false;
  bool Dragged = false;
  QString CursorText;
};

#endif

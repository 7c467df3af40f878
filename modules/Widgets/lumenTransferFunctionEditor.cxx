#include "lumenTransferFunctionEditor.h"

#include "lumenError.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace
{
using lumen::TransferFunctionCurve;
namespace Editing = lumen::TransferFunctionEditing;

constexpr double Margin = 8.0;           // left and right
constexpr double TextRow = 18.0;         // the cursor's value at the top
constexpr double BarHeight = 18.0;       // the colour bar
constexpr double Gap = 6.0;              // between the opacity area and the bar
constexpr double AxisRow = 16.0;         // the value axis's labels
constexpr double GradientRow = 44.0;     // the gradient-opacity row
constexpr double GradientAxisRow = 14.0; // its axis labels at the bottom
constexpr double Handle = 8.0;           // a handle's side in pixels
constexpr double PickRadius = 6.0;       // how near a handle a click must be, in pixels

QColor ToQColor(const std::array<double, 3>& c, double alpha = 1.0)
{
  return QColor::fromRgbF(c[0], c[1], c[2], alpha);
}

QString FormatValue(double v)
{
  return QString::number(v, 'g', std::abs(v) >= 1000 ? 6 : 4);
}
}

lumenTransferFunctionEditor::lumenTransferFunctionEditor(QWidget* parent)
  : QWidget(parent)
{
  this->setMouseTracking(true);
  this->setFocusPolicy(Qt::StrongFocus);
  this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  this->setToolTip(tr("Drag a handle to move it; double-click to add a point (on a colour "
                      "handle: choose its colour); right-click or Delete removes"));
  this->Preset.Color = { { 0, 1, 1, 1 }, { 1, 1, 1, 1 } };
  this->Preset.Opacity = { { 0, 0 }, { 1, 1 } };
  this->UpdateAxis();
}

lumenTransferFunctionEditor::~lumenTransferFunctionEditor() = default;

QSize lumenTransferFunctionEditor::sizeHint() const
{
  return { 360, 260 };
}

QSize lumenTransferFunctionEditor::minimumSizeHint() const
{
  return { 200, 200 };
}

void lumenTransferFunctionEditor::setPreset(const lumen::Preset& preset)
{
  this->Preset = preset;
  if (this->Selected >= 0 &&
    static_cast<std::size_t>(this->Selected) >=
      Editing::PointCount(this->Preset, this->SelectedCurve))
  {
    this->Selected = -1;
  }
  this->Dragging = false;
  this->UpdateAxis();
  this->update();
}

void lumenTransferFunctionEditor::setHistogram(const lumen::ScalarHistogram& histogram)
{
  this->Histogram = histogram;
  this->UpdateAxis();
  this->update();
}

void lumenTransferFunctionEditor::setGradientHistogram(const lumen::ScalarHistogram& histogram)
{
  this->GradientHistogram = histogram;
  this->UpdateAxis();
  this->update();
}

void lumenTransferFunctionEditor::UpdateAxis()
{
  double top = this->GradientHistogram.Total > 0 ? this->GradientHistogram.High : 0.0;
  for (const lumen::OpacityPoint& p : this->Preset.GradientOpacity)
  {
    top = std::max(top, p.Value);
  }
  this->GradientHigh = top > 0.0 ? top : 1.0;

  double low = HUGE_VAL, high = -HUGE_VAL;
  if (this->Histogram.Total > 0)
  {
    low = this->Histogram.Low;
    high = this->Histogram.High;
  }
  for (const lumen::ColorPoint& p : this->Preset.Color)
  {
    low = std::min(low, p.Value);
    high = std::max(high, p.Value);
  }
  for (const lumen::OpacityPoint& p : this->Preset.Opacity)
  {
    low = std::min(low, p.Value);
    high = std::max(high, p.Value);
  }
  if (low > high)
  {
    low = 0.0;
    high = 1.0;
  }
  if (!(high > low))
  {
    low -= 0.5;
    high += 0.5;
  }
  this->Low = low;
  this->High = high;
}

QRectF lumenTransferFunctionEditor::opacityArea() const
{
  const double bottom = this->height() - GradientAxisRow - GradientRow - AxisRow - BarHeight - Gap;
  return { Margin, TextRow, std::max(1.0, this->width() - 2 * Margin),
    std::max(1.0, bottom - TextRow) };
}

QRectF lumenTransferFunctionEditor::colorBar() const
{
  const QRectF area = this->opacityArea();
  return { area.left(), area.bottom() + Gap, area.width(), BarHeight };
}

QRectF lumenTransferFunctionEditor::gradientArea() const
{
  const QRectF bar = this->colorBar();
  return { bar.left(), bar.bottom() + AxisRow, bar.width(), GradientRow };
}

QRectF lumenTransferFunctionEditor::AreaOf(TransferFunctionCurve curve) const
{
  return curve == TransferFunctionCurve::GradientOpacity ? this->gradientArea()
                                                         : this->opacityArea();
}

double lumenTransferFunctionEditor::CurveValueOfX(TransferFunctionCurve curve, double x) const
{
  if (curve != TransferFunctionCurve::GradientOpacity)
  {
    return this->valueOfX(x);
  }
  const QRectF area = this->gradientArea();
  return std::clamp((x - area.left()) / area.width(), 0.0, 1.0) * this->GradientHigh;
}

double lumenTransferFunctionEditor::CurveAlphaOfY(TransferFunctionCurve curve, double y) const
{
  const QRectF area = this->AreaOf(curve);
  return std::clamp((area.bottom() - y) / area.height(), 0.0, 1.0);
}

QPointF lumenTransferFunctionEditor::CurvePoint(
  TransferFunctionCurve curve, double value, double alpha) const
{
  const QRectF area = this->AreaOf(curve);
  const double x = curve == TransferFunctionCurve::GradientOpacity
    ? area.left() + value / this->GradientHigh * area.width()
    : this->xOfValue(value);
  return { x, area.bottom() - alpha * area.height() };
}

QPointF lumenTransferFunctionEditor::gradientHandle(std::size_t index) const
{
  const lumen::OpacityPoint& p = this->Preset.GradientOpacity.at(index);
  return this->CurvePoint(TransferFunctionCurve::GradientOpacity, p.Value, p.Alpha);
}

double lumenTransferFunctionEditor::xOfValue(double value) const
{
  const QRectF area = this->opacityArea();
  return area.left() + (value - this->Low) / (this->High - this->Low) * area.width();
}

double lumenTransferFunctionEditor::valueOfX(double x) const
{
  const QRectF area = this->opacityArea();
  const double t = std::clamp((x - area.left()) / area.width(), 0.0, 1.0);
  return this->Low + t * (this->High - this->Low);
}

double lumenTransferFunctionEditor::yOfAlpha(double alpha) const
{
  const QRectF area = this->opacityArea();
  return area.bottom() - alpha * area.height();
}

double lumenTransferFunctionEditor::alphaOfY(double y) const
{
  const QRectF area = this->opacityArea();
  return std::clamp((area.bottom() - y) / area.height(), 0.0, 1.0);
}

QPointF lumenTransferFunctionEditor::opacityHandle(std::size_t index) const
{
  const lumen::OpacityPoint& p = this->Preset.Opacity.at(index);
  return { this->xOfValue(p.Value), this->yOfAlpha(p.Alpha) };
}

QPointF lumenTransferFunctionEditor::colorHandle(std::size_t index) const
{
  return { this->xOfValue(this->Preset.Color.at(index).Value), this->colorBar().center().y() };
}

lumenTransferFunctionEditor::Hit lumenTransferFunctionEditor::HitTest(const QPointF& position) const
{
  Hit hit;
  const QRectF area = this->opacityArea();
  const QRectF bar = this->colorBar();
  const double valuePerPixel = (this->High - this->Low) / area.width();
  const QRectF grab(-PickRadius, -PickRadius, 2 * PickRadius, 2 * PickRadius);
  if (area.adjusted(grab.left(), grab.top(), grab.right(), grab.bottom()).contains(position) &&
    position.y() < bar.top())
  {
    hit.Curve = TransferFunctionCurve::Opacity;
    if (this->Preset.Opacity.empty())
    {
      return hit;
    }
    const auto index = Editing::PickOpacityPoint(this->Preset, TransferFunctionCurve::Opacity,
      this->Low + (position.x() - area.left()) * valuePerPixel,
      (area.bottom() - position.y()) / area.height(), PickRadius * valuePerPixel,
      PickRadius / area.height());
    hit.Index = index ? static_cast<int>(*index) : -1;
    return hit;
  }
  if (bar.adjusted(0, -Gap / 2, 0, Gap / 2).contains(position))
  {
    hit.Curve = TransferFunctionCurve::Color;
    const auto index = Editing::PickColorPoint(this->Preset,
      this->Low + (position.x() - area.left()) * valuePerPixel, PickRadius * valuePerPixel);
    hit.Index = index ? static_cast<int>(*index) : -1;
    return hit;
  }
  const QRectF gradient = this->gradientArea();
  if (gradient.adjusted(grab.left(), grab.top(), grab.right(), grab.bottom()).contains(position) &&
    position.y() > bar.bottom() + Gap / 2)
  {
    hit.Curve = TransferFunctionCurve::GradientOpacity;
    if (this->Preset.GradientOpacity.empty())
    {
      return hit;
    }
    const double perPixel = this->GradientHigh / gradient.width();
    const auto index = Editing::PickOpacityPoint(this->Preset,
      TransferFunctionCurve::GradientOpacity, (position.x() - gradient.left()) * perPixel,
      (gradient.bottom() - position.y()) / gradient.height(), PickRadius * perPixel,
      PickRadius / gradient.height());
    hit.Index = index ? static_cast<int>(*index) : -1;
    return hit;
  }
  hit.Index = -2; // outside the three
  return hit;
}

void lumenTransferFunctionEditor::Select(const Hit& hit)
{
  this->SelectedCurve = hit.Curve;
  this->Selected = hit.Index >= 0 ? hit.Index : -1;
  this->update();
}

void lumenTransferFunctionEditor::Edited(bool finished)
{
  this->update();
  emit this->changed(this->Preset);
  if (finished)
  {
    emit this->editFinished(this->Preset);
  }
}

void lumenTransferFunctionEditor::setPointColor(std::size_t index, const QColor& color)
{
  Editing::SetPointColor(this->Preset, index, { { color.redF(), color.greenF(), color.blueF() } });
  this->Edited(true);
}

void lumenTransferFunctionEditor::RemoveSelected()
{
  if (this->Selected < 0)
  {
    return;
  }
  if (Editing::RemovePoint(
        this->Preset, this->SelectedCurve, static_cast<std::size_t>(this->Selected)))
  {
    this->Selected = -1;
    this->Edited(true);
  }
}

void lumenTransferFunctionEditor::mousePressEvent(QMouseEvent* event)
{
  const Hit hit = this->HitTest(event->localPos());
  if (event->button() == Qt::LeftButton)
  {
    this->Select(hit);
    this->Dragging = this->Selected >= 0;
    this->Dragged = false;
  }
  else if (event->button() == Qt::RightButton && hit.Index >= 0)
  {
    this->Select(hit);
    this->RemoveSelected();
  }
  event->accept();
}

void lumenTransferFunctionEditor::mouseMoveEvent(QMouseEvent* event)
{
  const QPointF pos = event->localPos();
  if (this->Dragging && (event->buttons() & Qt::LeftButton) && this->Selected >= 0)
  {
    const auto index = static_cast<std::size_t>(this->Selected);
    const double value = this->valueOfX(pos.x());
    if (this->SelectedCurve == TransferFunctionCurve::Color)
    {
      Editing::MoveColorPoint(this->Preset, index, value);
    }
    else
    {
      Editing::MoveOpacityPoint(this->Preset, this->SelectedCurve, index,
        this->CurveValueOfX(this->SelectedCurve, pos.x()),
        this->CurveAlphaOfY(this->SelectedCurve, pos.y()));
    }
    this->Dragged = true;
    this->Edited(false);
  }
  this->UpdateCursorText(pos);
}

void lumenTransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event)
{
  if (event->button() == Qt::LeftButton && this->Dragging)
  {
    this->Dragging = false;
    if (this->Dragged)
    {
      this->Dragged = false;
      emit this->editFinished(this->Preset);
    }
  }
}

void lumenTransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event)
{
  if (event->button() != Qt::LeftButton)
  {
    return;
  }
  this->Dragging = false;
  const QPointF pos = event->localPos();
  const Hit hit = this->HitTest(pos);
  if (hit.Index == -2)
  {
    return;
  }
  if (hit.Curve == TransferFunctionCurve::Color && hit.Index >= 0)
  {
    this->Select(hit);
    const std::size_t index = static_cast<std::size_t>(hit.Index);
    const lumen::ColorPoint& p = this->Preset.Color[index];
    const QColor color = QColorDialog::getColor(
      QColor::fromRgbF(p.R, p.G, p.B), this, tr("Colour at %1").arg(FormatValue(p.Value)));
    if (color.isValid())
    {
      this->setPointColor(index, color);
    }
    return;
  }
  if (hit.Index >= 0)
  {
    this->Select(hit);
    return;
  }
  Hit added;
  added.Curve = hit.Curve;
  added.Index = static_cast<int>(hit.Curve == TransferFunctionCurve::Color
      ? Editing::AddColorPoint(this->Preset, this->valueOfX(pos.x()))
      : Editing::AddOpacityPoint(this->Preset, hit.Curve, this->CurveValueOfX(hit.Curve, pos.x()),
          this->CurveAlphaOfY(hit.Curve, pos.y())));
  this->Select(added);
  this->Edited(true);
}

void lumenTransferFunctionEditor::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace)
  {
    this->RemoveSelected();
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

void lumenTransferFunctionEditor::leaveEvent(QEvent* event)
{
  this->CursorText.clear();
  this->update();
  QWidget::leaveEvent(event);
}

void lumenTransferFunctionEditor::UpdateCursorText(const QPointF& position)
{
  const QRectF area = this->opacityArea();
  const QRectF bar = this->colorBar();
  QString text;
  const QRectF gradient = this->gradientArea();
  if (gradient.contains(position))
  {
    text =
      tr("gradient %1 /mm   opacity %2")
        .arg(FormatValue(this->CurveValueOfX(TransferFunctionCurve::GradientOpacity, position.x())))
        .arg(this->CurveAlphaOfY(TransferFunctionCurve::GradientOpacity, position.y()), 0, 'f', 3);
  }
  else if (position.x() >= area.left() && position.x() <= area.right() &&
    position.y() >= area.top() && position.y() <= bar.bottom())
  {
    const double value = this->valueOfX(position.x());
    text = tr("value %1").arg(FormatValue(value));
    if (position.y() <= area.bottom())
    {
      text += tr("   opacity %1").arg(this->alphaOfY(position.y()), 0, 'f', 3);
    }
    else
    {
      const auto c = Editing::ColorAt(this->Preset, value);
      text +=
        tr("   colour %1, %2, %3").arg(c[0], 0, 'f', 2).arg(c[1], 0, 'f', 2).arg(c[2], 0, 'f', 2);
    }
  }
  if (text != this->CursorText)
  {
    this->CursorText = text;
    this->update();
  }
}

void lumenTransferFunctionEditor::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.fillRect(this->rect(), this->palette().window());
  const QRectF area = this->opacityArea();
  painter.fillRect(area, QColor(28, 28, 30));
  this->PaintHistogram(painter, area);
  this->PaintOpacity(painter, area);
  this->PaintColorBar(painter, this->colorBar());
  this->PaintAxis(painter, area);
  this->PaintGradient(painter, this->gradientArea());

  painter.setPen(this->palette().color(QPalette::WindowText));
  QString top = this->CursorText;
  if (!this->Preset.TransferFunction2D.empty())
  {
    top = tr("this preset classifies with its 2D function: these points are not used");
  }
  else if (this->Preset.IsoContour)
  {
    top += (top.isEmpty() ? QString() : QString("   ")) +
      tr("(opacity from the iso-contour, not these points)");
  }
  painter.drawText(
    QRectF(Margin, 0, this->width() - 2 * Margin, TextRow), Qt::AlignLeft | Qt::AlignVCenter, top);
}

void lumenTransferFunctionEditor::PaintHistogram(QPainter& painter, const QRectF& area) const
{
  const auto& counts = this->Histogram.Counts;
  if (this->Histogram.Total == 0 || counts.empty())
  {
    return;
  }
  const double top =
    std::log1p(static_cast<double>(*std::max_element(counts.begin(), counts.end())));
  const double width = (this->Histogram.High - this->Histogram.Low) / counts.size();
  for (std::size_t b = 0; b < counts.size(); ++b)
  {
    if (!counts[b])
    {
      continue;
    }
    const double lo = this->Histogram.Low + b * width;
    const double x0 = this->xOfValue(lo);
    const double x1 = std::max(x0 + 1.0, this->xOfValue(lo + width));
    const double h = std::log1p(static_cast<double>(counts[b])) / top * area.height();
    painter.fillRect(QRectF(x0, area.bottom() - h, x1 - x0, h), QColor(95, 95, 100));
  }
}

void lumenTransferFunctionEditor::PaintOpacity(QPainter& painter, const QRectF& area) const
{
  painter.setPen(QPen(QColor(70, 70, 75), 1, Qt::DotLine));
  for (double a : { 0.25, 0.5, 0.75 })
  {
    painter.drawLine(
      QPointF(area.left(), this->yOfAlpha(a)), QPointF(area.right(), this->yOfAlpha(a)));
  }
  const auto& points = this->Preset.Opacity;
  if (points.empty())
  {
    return;
  }
  // The function's colour under the curve, one column a pixel.
  for (int x = static_cast<int>(area.left()); x < static_cast<int>(area.right()); ++x)
  {
    const double value = this->valueOfX(x + 0.5);
    const double y = this->yOfAlpha(Editing::OpacityAt(points, value));
    painter.setPen(ToQColor(Editing::ColorAt(this->Preset, value), 0.45));
    painter.drawLine(QPointF(x + 0.5, area.bottom()), QPointF(x + 0.5, y));
  }
  QPainterPath line;
  line.moveTo(area.left(), this->yOfAlpha(points.front().Alpha));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    line.lineTo(this->opacityHandle(i));
  }
  line.lineTo(area.right(), this->yOfAlpha(points.back().Alpha));
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setPen(QPen(QColor(240, 240, 240), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.save();
  painter.setClipRect(area);
  painter.drawPath(line);
  painter.restore();
  painter.setRenderHint(QPainter::Antialiasing, false);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const bool selected = this->SelectedCurve == lumen::TransferFunctionCurve::Opacity &&
      this->Selected == static_cast<int>(i);
    const QPointF c = this->opacityHandle(i);
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(selected ? QColor(255, 160, 0) : QColor(235, 235, 235));
    painter.drawRect(QRectF(c.x() - Handle / 2, c.y() - Handle / 2, Handle, Handle));
  }
}

void lumenTransferFunctionEditor::PaintColorBar(QPainter& painter, const QRectF& bar) const
{
  for (int x = static_cast<int>(bar.left()); x < static_cast<int>(bar.right()); ++x)
  {
    painter.setPen(ToQColor(Editing::ColorAt(this->Preset, this->valueOfX(x + 0.5))));
    painter.drawLine(QPointF(x + 0.5, bar.top()), QPointF(x + 0.5, bar.bottom()));
  }
  painter.setPen(QPen(QColor(20, 20, 20), 1));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(bar);
  for (std::size_t i = 0; i < this->Preset.Color.size(); ++i)
  {
    const lumen::ColorPoint& p = this->Preset.Color[i];
    const bool selected = this->SelectedCurve == lumen::TransferFunctionCurve::Color &&
      this->Selected == static_cast<int>(i);
    const double x = this->xOfValue(p.Value);
    painter.setPen(QPen(selected ? QColor(255, 160, 0) : QColor(10, 10, 10), selected ? 2 : 1));
    painter.setBrush(QColor::fromRgbF(p.R, p.G, p.B));
    painter.drawRect(QRectF(x - Handle / 2, bar.top() - 2, Handle, bar.height() + 4));
  }
}

void lumenTransferFunctionEditor::PaintAxis(QPainter& painter, const QRectF& area) const
{
  painter.setPen(this->palette().color(QPalette::WindowText));
  const double y = this->colorBar().bottom() + 1;
  const QRectF row(area.left(), y, area.width(), AxisRow - 1);
  painter.drawText(row, Qt::AlignLeft | Qt::AlignVCenter, FormatValue(this->Low));
  painter.drawText(row, Qt::AlignRight | Qt::AlignVCenter, FormatValue(this->High));
  painter.drawText(
    row, Qt::AlignHCenter | Qt::AlignVCenter, FormatValue(0.5 * (this->Low + this->High)));
}

void lumenTransferFunctionEditor::PaintGradient(QPainter& painter, const QRectF& area) const
{
  painter.fillRect(area, QColor(28, 28, 30));
  const auto& counts = this->GradientHistogram.Counts;
  if (this->GradientHistogram.Total > 0 && !counts.empty())
  {
    const double top =
      std::log1p(static_cast<double>(*std::max_element(counts.begin(), counts.end())));
    const double width = this->GradientHistogram.High / counts.size();
    for (std::size_t b = 0; b < counts.size(); ++b)
    {
      if (!counts[b])
      {
        continue;
      }
      const double x0 = this->CurvePoint(TransferFunctionCurve::GradientOpacity, b * width, 0).x();
      const double x1 = std::max(
        x0 + 1.0, this->CurvePoint(TransferFunctionCurve::GradientOpacity, (b + 1) * width, 0).x());
      const double h = std::log1p(static_cast<double>(counts[b])) / top * area.height();
      painter.fillRect(QRectF(x0, area.bottom() - h, x1 - x0, h), QColor(95, 95, 100));
    }
  }
  const auto& points = this->Preset.GradientOpacity;
  painter.setPen(this->palette().color(QPalette::WindowText));
  const QRectF labels(area.left(), area.bottom(), area.width(), GradientAxisRow);
  painter.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, "0");
  painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, FormatValue(this->GradientHigh));
  painter.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter,
    tr("gradient magnitude (value/mm): opacity factor"));
  if (points.empty())
  {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(area, Qt::AlignCenter, tr("no gradient modulation: double-click to add"));
    return;
  }
  QPainterPath line;
  line.moveTo(area.left(), this->gradientHandle(0).y());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    line.lineTo(this->gradientHandle(i));
  }
  line.lineTo(area.right(), this->gradientHandle(points.size() - 1).y());
  painter.save();
  painter.setClipRect(area.adjusted(-Handle, -Handle, Handle, Handle));
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setPen(QPen(QColor(240, 240, 240), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(line);
  painter.restore();
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const bool selected = this->SelectedCurve == TransferFunctionCurve::GradientOpacity &&
      this->Selected == static_cast<int>(i);
    const QPointF c = this->gradientHandle(i);
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(selected ? QColor(255, 160, 0) : QColor(235, 235, 235));
    painter.drawRect(QRectF(c.x() - Handle / 2, c.y() - Handle / 2, Handle, Handle));
  }
}

#include "widgets/views/camera_frame_view.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QFocusEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/detection.h"

namespace nesy::widgets {

namespace {

const QColor kBackground(28, 30, 34);    // the letterbox around the picture
const QColor kBoxColour(255, 214, 10);   // a box and its tag on any camera picture
const QColor kLitColour(255, 248, 140);  // a highlighted box: brighter
constexpr int kDimmedAlpha = 80;         // the other boxes while some are highlighted
constexpr int kMaskAlpha = 110;          // a mask's tint

// A hue per detection that neighbours do not share (golden-angle steps round the wheel).
QColor maskTint(int index) {
  return QColor::fromHsv((index * 137) % 360, 220, 255, kMaskAlpha);
}

}  // namespace

CameraFrameView::Box CameraFrameView::boxFromDetection(const perception::Detection& d) {
  Box box{QRectF(d.box.x_min, d.box.y_min, d.box.x_max - d.box.x_min, d.box.y_max - d.box.y_min),
          QString::fromStdString(d.label), d.score};
  if (!d.mask.empty() && d.mask.type() == CV_8UC1)
    box.mask = QImage(d.mask.data, d.mask.cols, d.mask.rows, static_cast<qsizetype>(d.mask.step),
                      QImage::Format_Grayscale8)
                   .copy();  // the Mat's buffer is not ours to keep
  return box;
}

CameraFrameView::CameraFrameView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraFrameView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setFocusPolicy(Qt::StrongFocus);
  setToolTip(tr("Click a box to select it; right-click, F2 or Delete to rename or delete it."));

  editor_ = new QLineEdit(this);
  editor_->setObjectName(QStringLiteral("boxRenameEditor"));
  editor_->setToolTip(tr("The detection's new label: Enter applies it, Escape cancels."));
  editor_->hide();
  editor_->installEventFilter(this);
  connect(editor_, &QLineEdit::returnPressed, this, [this] { finishRename(true); });

  menu_ = new QMenu(this);
  menu_->setObjectName(QStringLiteral("boxMenu"));
  renameAction_ = menu_->addAction(tr("&Rename…"));
  renameAction_->setObjectName(QStringLiteral("renameBoxAction"));
  renameAction_->setShortcut(Qt::Key_F2);
  renameAction_->setToolTip(tr("Give this detection another label (the atoms are derived again)."));
  deleteAction_ = menu_->addAction(tr("&Delete"));
  deleteAction_->setObjectName(QStringLiteral("deleteBoxAction"));
  deleteAction_->setShortcut(QKeySequence::Delete);
  deleteAction_->setToolTip(tr("Drop this detection: perception did not see it (the atoms are derived again)."));
  // The shortcuts are shown in the menu only; keyPressEvent handles them on the view.
  renameAction_->setShortcutContext(Qt::WidgetShortcut);
  deleteAction_->setShortcutContext(Qt::WidgetShortcut);
  connect(renameAction_, &QAction::triggered, this, [this] { beginRename(menuIndex_); });
  connect(deleteAction_, &QAction::triggered, this, [this] {
    if (menuIndex_ >= 0 && menuIndex_ < boxes_.size()) emit deleteRequested(menuIndex_);
  });
}

void CameraFrameView::setFrame(QImage frame, QList<Box> boxes, QImage overlay) {
  // The same frame and boxes again (the operator window refreshes often) keep the highlight.
  const bool same = frame.cacheKey() == frame_.cacheKey() && boxes.size() == boxes_.size() &&
                    std::equal(boxes.begin(), boxes.end(), boxes_.begin(), [](const Box& a, const Box& b) {
                      return a.rect == b.rect && a.label == b.label && a.score == b.score && a.mask == b.mask;
                    });
  frame_ = std::move(frame);
  boxes_ = std::move(boxes);
  if (same) return;
  finishRename(false);
  highlighted_.clear();
  if (depth_.size() != frame_.size()) depth_ = QImage();
  maskOverlay_ = overlay.isNull() && !frame_.isNull() ? maskOverlay(frame_.size(), boxes_) : std::move(overlay);
  update();
}

void CameraFrameView::setDepth(QImage depth) {
  depth_ = std::move(depth);
  update();
}

void CameraFrameView::setDepthShown(bool shown) {
  depthShown_ = shown;
  update();
}

bool CameraFrameView::hasMasks() const {
  return std::any_of(boxes_.begin(), boxes_.end(), [](const Box& b) { return !b.mask.isNull(); });
}

void CameraFrameView::setMasksShown(bool shown) {
  masksShown_ = shown;
  update();
}

void CameraFrameView::setHighlighted(int index) {
  setHighlighted(index >= 0 ? QList<int>{index} : QList<int>{});
}

void CameraFrameView::setHighlighted(QList<int> indices) {
  indices.erase(std::remove_if(indices.begin(), indices.end(),
                               [this](int i) { return i < 0 || i >= static_cast<int>(boxes_.size()); }),
                indices.end());
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  if (indices == highlighted_) return;
  highlighted_ = std::move(indices);
  update();
}

const QImage& CameraFrameView::shownImage() const {
  return depthShown_ && !depth_.isNull() ? depth_ : frame_;
}

QTransform CameraFrameView::imageToWidget() const {
  if (frame_.isNull()) return {};
  const QSizeF shown = QSizeF(frame_.size()).scaled(size(), Qt::KeepAspectRatio);
  const double scale = shown.width() / frame_.width();
  return QTransform::fromTranslate((width() - shown.width()) / 2, (height() - shown.height()) / 2).scale(scale, scale);
}

QRectF CameraFrameView::boxInWidget(int index) const {
  if (index < 0 || index >= boxes_.size()) return {};
  return imageToWidget().mapRect(boxes_[index].rect);
}

int CameraFrameView::boxAt(QPointF widgetPoint) const {
  int best = -1;
  double bestArea = 0;
  for (int i = 0; i < boxes_.size(); ++i) {
    const QRectF r = boxInWidget(i);
    const double area = r.width() * r.height();
    if (r.contains(widgetPoint) && (best < 0 || area < bestArea)) {
      best = i;
      bestArea = area;
    }
  }
  return best;
}

QString CameraFrameView::labelText(const Box& box) {
  return QStringLiteral("%1 %2").arg(box.label).arg(box.score, 0, 'f', 2);
}

QList<QRectF> CameraFrameView::placeLabels(const QList<QRectF>& boxes, const QList<QSizeF>& tagSizes,
                                           const QRectF& bounds) {
  QList<QRectF> placed;
  placed.reserve(boxes.size());
  for (qsizetype i = 0; i < boxes.size(); ++i) {
    const QRectF box = boxes[i];
    const QSizeF size = i < tagSizes.size() ? tagSizes[i] : QSizeF();
    const double w = size.width(), h = std::max(1.0, size.height());
    // Inside the bounds when the tag fits there.
    const auto clamp = [&](QPointF p) {
      if (w <= bounds.width()) p.setX(std::clamp(p.x(), bounds.left(), bounds.right() - w));
      if (h <= bounds.height()) p.setY(std::clamp(p.y(), bounds.top(), bounds.bottom() - h));
      return QRectF(p, size);
    };
    const QPointF preferred(box.left(), box.top() - h);  // on the box's top edge, left
    const auto overlap = [&placed](const QRectF& r) {
      double area = 0;
      for (const QRectF& other : placed) {
        const QRectF common = r.intersected(other);
        if (!common.isEmpty()) area += common.width() * common.height();
      }
      return area;
    };
    // Candidates round the box, nearest first: its top and bottom edges at its left and
    // right ends, just inside it, beside it; then rows further up and down, steps along.
    QList<QPointF> candidates = {preferred,
                                 {box.right() - w, box.top() - h},
                                 {box.left(), box.bottom()},
                                 {box.right() - w, box.bottom()},
                                 {box.left(), box.top()},
                                 {box.left(), box.bottom() - h},
                                 {box.right(), box.top()},
                                 {box.left() - w, box.top()}};
    const int rows = static_cast<int>(std::ceil(std::max(bounds.height(), box.height() + 2 * h) / h)) + 1;
    const int columns = 8;
    QList<std::pair<double, QPointF>> far;
    for (int r = -rows; r <= rows; ++r) {
      for (int c = -columns; c <= columns; ++c) {
        const QPointF p(box.left() + c * w / 4, box.top() - h + r * h);
        far.append({std::abs(p.x() - preferred.x()) + 2 * std::abs(p.y() - preferred.y()), p});
      }
    }
    std::stable_sort(far.begin(), far.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [cost, p] : far) candidates.append(p);

    QRectF best;
    double bestOverlap = std::numeric_limits<double>::infinity();
    for (const QPointF& p : candidates) {
      const QRectF r = clamp(p);
      const double o = overlap(r);
      if (o < bestOverlap) {
        best = r;
        bestOverlap = o;
        if (o <= 0) break;
      }
    }
    placed.append(best);
  }
  return placed;
}

QList<QRectF> CameraFrameView::labelRects() const {
  if (frame_.isNull()) return {};
  const QTransform toWidget = imageToWidget();
  const QFontMetrics metrics(font());
  QList<QRectF> rects;
  QList<QSizeF> sizes;
  for (const Box& b : boxes_) {
    rects.append(toWidget.mapRect(b.rect));
    sizes.append(QSizeF(metrics.horizontalAdvance(labelText(b)) + 6, metrics.height()));
  }
  return placeLabels(rects, sizes, QRectF(rect()));
}

QImage CameraFrameView::maskOverlay(QSize frameSize, const QList<Box>& boxes) {
  const bool any = std::any_of(boxes.begin(), boxes.end(), [](const Box& b) { return !b.mask.isNull(); });
  if (frameSize.isEmpty() || !any) return {};
  QImage overlay(frameSize, QImage::Format_ARGB32_Premultiplied);
  overlay.fill(Qt::transparent);
  const QRect frameRect(QPoint(0, 0), frameSize);
  for (int i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    if (b.mask.isNull() || b.mask.size() != frameSize) continue;
    const QImage mask = b.mask.convertToFormat(QImage::Format_Grayscale8);
    const QRgb premultiplied = qPremultiply(maskTint(i).rgba());
    // A mask is inside its box (detection.h); the box bounds the loop, padded for rounding.
    const QRect area = b.rect.toAlignedRect().adjusted(-1, -1, 1, 1).intersected(frameRect);
    for (int y = area.top(); y <= area.bottom(); ++y) {
      const uchar* in = mask.constScanLine(y);
      auto* out = reinterpret_cast<QRgb*>(overlay.scanLine(y));
      for (int x = area.left(); x <= area.right(); ++x)
        if (in[x] != 0) out[x] = premultiplied;
    }
  }
  return overlay;
}

void CameraFrameView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  const QImage& image = shownImage();
  if (image.isNull()) return;
  const QTransform toWidget = imageToWidget();
  const QRectF target = toWidget.mapRect(QRectF(frame_.rect()));
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, image);
  if (masksShown_ && !maskOverlay_.isNull()) painter.drawImage(target, maskOverlay_);

  painter.setRenderHint(QPainter::Antialiasing);
  // Tags where they do not cover each other; painted after every box, so no box's frame
  // crosses a tag's text.
  const QList<QRectF> tags = labelRects();
  const auto colourOf = [this](bool lit) {
    QColor colour = lit ? kLitColour : kBoxColour;
    if (!lit && !highlighted_.isEmpty()) colour.setAlpha(kDimmedAlpha);
    return colour;
  };
  const auto drawBox = [&](int i, bool lit) {
    const QRectF r = toWidget.mapRect(boxes_[i].rect);
    if (lit) {  // a dark rim keeps the lit box visible on a bright block
      painter.setPen(QPen(QColor(0, 0, 0, 160), 5));
      painter.drawRect(r);
    }
    painter.setPen(QPen(colourOf(lit), lit ? 3 : 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
  };
  const auto drawTag = [&](int i, bool lit) {
    const QRectF r = toWidget.mapRect(boxes_[i].rect);
    const QRectF tag = tags.value(i);
    const QColor colour = colourOf(lit);
    // A tag moved away from its box points back at it.
    if (!tag.adjusted(-1, -1, 1, 1).intersects(r)) {
      const QPointF from(std::clamp(r.center().x(), tag.left(), tag.right()),
                         std::clamp(r.center().y(), tag.top(), tag.bottom()));
      const QPointF to(std::clamp(from.x(), r.left(), r.right()), std::clamp(from.y(), r.top(), r.bottom()));
      painter.setPen(QPen(colour, 1));
      painter.drawLine(from, to);
    }
    painter.fillRect(tag, colour);
    painter.setPen(!lit && !highlighted_.isEmpty() ? QColor(0, 0, 0, kDimmedAlpha) : QColor(Qt::black));
    painter.drawText(tag.adjusted(3, 0, -3, 0), Qt::AlignVCenter | Qt::AlignLeft, labelText(boxes_[i]));
  };
  for (int i = 0; i < boxes_.size(); ++i)
    if (!highlighted_.contains(i)) drawBox(i, false);
  for (const int i : highlighted_) drawBox(i, true);  // on top of the others
  for (int i = 0; i < boxes_.size(); ++i)
    if (!highlighted_.contains(i)) drawTag(i, false);
  for (const int i : highlighted_) drawTag(i, true);
}

void CameraFrameView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) {
    QWidget::mousePressEvent(event);
    return;
  }
  setFocus(Qt::MouseFocusReason);
  const int index = boxAt(event->position());
  setHighlighted(index);
  if (index >= 0) emit boxClicked(index);
}

void CameraFrameView::contextMenuEvent(QContextMenuEvent* event) {
  // From the keyboard (the menu key), the menu is about the selected box.
  int index = event->reason() == QContextMenuEvent::Mouse ? boxAt(event->pos()) : -1;
  if (index < 0 && event->reason() != QContextMenuEvent::Mouse && highlighted_.size() == 1) index = highlighted_[0];
  if (index < 0) return;
  setHighlighted(index);
  menuIndex_ = index;
  const QPoint at = event->reason() == QContextMenuEvent::Mouse ? event->globalPos()
                                                                : mapToGlobal(boxInWidget(index).center().toPoint());
  // popup, not exec: no nested event loop, and the menu can be driven from a test.
  menu_->popup(at);
}

void CameraFrameView::keyPressEvent(QKeyEvent* event) {
  const int selected = highlighted_.size() == 1 ? highlighted_[0] : -1;
  const int count = static_cast<int>(boxes_.size());
  switch (event->key()) {
    case Qt::Key_F2:
      if (selected >= 0) beginRename(selected);
      return;
    case Qt::Key_Delete:
      if (selected >= 0) emit deleteRequested(selected);
      return;
    case Qt::Key_Right:
    case Qt::Key_Left:
      // Arrows walk the boxes, so the keyboard alone can select one.
      if (count > 0) {
        const int step = event->key() == Qt::Key_Right ? 1 : count - 1;
        const int next = selected < 0 ? 0 : (selected + step) % count;
        setHighlighted(next);
        emit boxClicked(next);
      }
      return;
    default:
      QWidget::keyPressEvent(event);
  }
}

void CameraFrameView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (renaming_ >= 0) placeEditor();
}

void CameraFrameView::beginRename(int index) {
  if (index < 0 || index >= boxes_.size()) return;
  renaming_ = index;
  setHighlighted(index);
  editor_->setText(boxes_[index].label);
  editor_->selectAll();
  placeEditor();
  editor_->show();
  editor_->raise();
  editor_->setFocus(Qt::OtherFocusReason);
}

void CameraFrameView::placeEditor() {
  // Over the box's tag, as wide as the box (at least readable), kept inside the view.
  const QRectF box = boxInWidget(renaming_);
  const int h = editor_->sizeHint().height();
  const int w = std::min(width(), std::max(static_cast<int>(box.width()), 160));
  const int x = std::clamp(static_cast<int>(box.left()), 0, std::max(0, width() - w));
  const int y = std::clamp(static_cast<int>(box.top()) - h, 0, std::max(0, height() - h));
  editor_->setGeometry(x, y, w, h);
}

void CameraFrameView::finishRename(bool commit) {
  if (renaming_ < 0) return;
  const int index = renaming_;
  renaming_ = -1;  // first: hiding the editor moves focus, which comes back here
  const QString text = editor_->text().trimmed();
  const bool hadFocus = editor_->hasFocus();
  editor_->hide();
  if (hadFocus) setFocus(Qt::OtherFocusReason);
  if (commit && !text.isEmpty() && index < boxes_.size() && text != boxes_[index].label)
    emit renameRequested(index, text);
}

bool CameraFrameView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == editor_) {
    if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
      finishRename(false);
      return true;
    }
    // Clicking elsewhere applies the edit, as a table cell does; the editor's own context
    // menu taking focus does not.
    if (event->type() == QEvent::FocusOut && static_cast<QFocusEvent*>(event)->reason() != Qt::PopupFocusReason)
      finishRename(true);
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace nesy::widgets

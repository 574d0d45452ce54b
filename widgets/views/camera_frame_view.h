#pragma once

#include <QImage>
#include <QList>
#include <QRectF>
#include <QString>
#include <QTransform>
#include <QWidget>

class QAction;
class QLineEdit;
class QMenu;

namespace nesy::perception {
struct Detection;
}

namespace nesy::widgets {

// A camera frame scaled to fit (aspect kept, letterboxed), with each detection's box and
// "label score" drawn over it, optionally its mask as a translucent tint, and one or more
// boxes lit up. A left click on a box selects it (boxClicked); the context menu, F2 and
// Delete ask to rename or delete it — the view only asks: the owner changes the detections
// and sets the frame again. Painted with QPainter, so it renders under -platform offscreen.
class CameraFrameView : public QWidget {
  Q_OBJECT

 public:
  struct Box {
    QRectF rect;  // image pixels
    QString label;
    double score = 0;
    QImage mask = {};  // frame-sized, 8-bit, non-zero inside; null = box only
  };
  // A box from core's detection (its mask converted when it has one).
  [[nodiscard]] static Box boxFromDetection(const perception::Detection& detection);

  explicit CameraFrameView(QWidget* parent = nullptr);

  // The tinted masks of all `boxes` in one image of `frameSize`, premultiplied, so painting
  // stays one drawImage per frame; null when no box has a mask. Pure: any thread.
  [[nodiscard]] static QImage maskOverlay(QSize frameSize, const QList<Box>& boxes);

  // Clears the highlight and cancels a rename in progress (the indices may mean other boxes).
  // `overlay` is maskOverlay(frame.size(), boxes) when the caller made it already (off the
  // UI thread); null = made here.
  void setFrame(QImage frame, QList<Box> boxes, QImage overlay = {});
  [[nodiscard]] const QImage& frame() const { return frame_; }
  [[nodiscard]] const QList<Box>& boxes() const { return boxes_; }

  // The depth picture of the same frame (same size, aligned with the colour image), shown
  // instead of the colour image while depth is shown; null = none.
  void setDepth(QImage depth);
  [[nodiscard]] bool hasDepth() const { return !depth_.isNull(); }
  void setDepthShown(bool shown);
  [[nodiscard]] bool depthShown() const { return depthShown_; }

  [[nodiscard]] bool hasMasks() const;
  void setMasksShown(bool shown);
  [[nodiscard]] bool masksShown() const { return masksShown_; }

  // The boxes lit up (thicker, brighter; the others dimmed); -1 or an empty list = none.
  void setHighlighted(int index);
  void setHighlighted(QList<int> indices);
  [[nodiscard]] const QList<int>& highlighted() const { return highlighted_; }

  // Where the boxes' "label score" tags go (all in one coordinate system): each next to its
  // box — above its left corner when that is free, else the nearest free place around it —
  // inside `bounds` when a tag fits there, and no two tags overlapping (when `bounds` has
  // room for them all; else the least overlap). Tags are placed in box order. Pure.
  [[nodiscard]] static QList<QRectF> placeLabels(const QList<QRectF>& boxes, const QList<QSizeF>& tagSizes,
                                                 const QRectF& bounds);
  // The tags as painted now, in widget pixels (placeLabels over the boxes in the widget).
  [[nodiscard]] QList<QRectF> labelRects() const;
  // A box's tag text ("red block 0.75").
  [[nodiscard]] static QString labelText(const Box& box);

  // Image pixels → widget pixels, the letterbox used for painting and hit-testing alike.
  [[nodiscard]] QTransform imageToWidget() const;
  [[nodiscard]] QRectF boxInWidget(int index) const;
  // The box under a widget point (the smallest, when boxes nest), or -1.
  [[nodiscard]] int boxAt(QPointF widgetPoint) const;

  // Opens the inline editor over box `index`: Enter emits renameRequested, Escape cancels.
  void beginRename(int index);
  [[nodiscard]] QLineEdit* renameEditor() const { return editor_; }
  // The box's context menu (Rename…, Delete), for the box it was last opened on.
  [[nodiscard]] QMenu* boxMenu() const { return menu_; }
  [[nodiscard]] QAction* renameAction() const { return renameAction_; }
  [[nodiscard]] QAction* deleteAction() const { return deleteAction_; }

  [[nodiscard]] QSize sizeHint() const override { return {320, 180}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {160, 90}; }

 signals:
  void boxClicked(int index);
  void renameRequested(int index, const QString& newLabel);
  void deleteRequested(int index);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  [[nodiscard]] const QImage& shownImage() const;
  void finishRename(bool commit);
  void placeEditor();

  QImage frame_;
  QImage depth_;
  QList<Box> boxes_;
  QImage maskOverlay_;
  QList<int> highlighted_;
  bool masksShown_ = false;
  bool depthShown_ = false;
  QLineEdit* editor_ = nullptr;
  int renaming_ = -1;
  QMenu* menu_ = nullptr;
  QAction* renameAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
  int menuIndex_ = -1;
};

}  // namespace nesy::widgets

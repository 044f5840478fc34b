// SlamParamsPanel: the RatSLAM parameters a user tunes, with the paper's Table XII defaults and
// each parameter's meaning as its tooltip. Edits emit paramsEdited() with the full parameter set.
#pragma once

#include <QWidget>

#include "ratslam/ratslam_params.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QSpinBox;

namespace lodestone::app {

class SlamParamsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SlamParamsPanel(QWidget* parent = nullptr);

  // Shows `p`; parameters without a control keep their values in params().
  void setParams(const lodestone::RatSlamParams& p);
  lodestone::RatSlamParams params() const;

 signals:
  void paramsEdited(const lodestone::RatSlamParams& params);

 private:
  QDoubleSpinBox* addDouble(QFormLayout* form, const QString& label, const QString& tip, double lo, double hi,
                            int decimals, double step);
  QSpinBox* addInt(QFormLayout* form, const QString& label, const QString& tip, int lo, int hi, int step = 1);
  void emitEdited();

  lodestone::RatSlamParams base_;
  bool loading_ = false;
  QDoubleSpinBox* threshold_;
  QSpinBox* recency_;
  QSpinBox* dimXy_;
  QDoubleSpinBox* inject_;
  QDoubleSpinBox* sigma_;
  QComboBox* components_;
  QSpinBox* sequence_;
  QDoubleSpinBox* cellSize_;
  QSpinBox* dimTh_;
  QDoubleSpinBox* expThreshold_;
  QDoubleSpinBox* correction_;
  QSpinBox* loops_;
};

}  // namespace lodestone::app

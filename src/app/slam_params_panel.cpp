// The parameter form: Table XII first (match threshold, recency, pose cell xy dimension, injection
// energy), then the local view and the standard RatSLAM settings.
#include "slam_params_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace lodestone::app {

SlamParamsPanel::SlamParamsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("slamParamsPanel"));
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  auto* head = new QLabel(tr("<b>Table XII</b> (paper defaults)"), this);
  form->addRow(head);
  threshold_ = addDouble(form, tr("Match threshold"),
                         tr("Local view: a new view template is made when the best match weight (product of Gaussian "
                            "kernels over the field components) is below this. Paper: 0.5."),
                         0.01, 1.0, 2, 0.05);
  recency_ = addInt(form, tr("Recency (samples)"),
                    tr("Templates created within this many samples are not match candidates, so the reading just "
                       "taken does not match itself (40 samples = 8 s at 5 Hz). Paper: 40."),
                    0, 10000, 5);
  dimXy_ = addInt(form, tr("Pose cells x-y"),
                  tr("Number of pose cells along x and along y; the network wraps, so the space covered is this "
                     "times the cell size. Paper: 37."),
                  5, 201, 2);
  inject_ = addDouble(form, tr("Injection energy"),
                      tr("Energy a matched view template injects at the pose cells it was remembered with; larger "
                         "values snap the packet faster but also to false matches. Paper: 0.03."),
                      0.0, 1.0, 3, 0.005);
  form->addRow(new QLabel(tr("<b>Local view</b>"), this));
  sigma_ = addDouble(form, tr("Kernel sigma (\u00b5T)"),
                     tr("Standard deviation of the Gaussian kernel comparing a reading with a template, per "
                        "component. Paper: 0.67 \u00b5T."),
                     0.05, 20.0, 2, 0.05);
  components_ = new QComboBox(this);
  components_->addItem(tr("X', Y', Z' (paper)"), int(ViewComponents::SensorXyz));
  components_->addItem(tr("H, Z (heading-invariant)"), int(ViewComponents::TiltHz));
  components_->addItem(tr("F, H, Z (heading-invariant)"), int(ViewComponents::TiltFhz));
  components_->addItem(tr("F only"), int(ViewComponents::F));
  components_->setToolTip(tr("What a template holds: the sensor-frame components of the paper's eq. (7), or the "
                             "tilt-compensated horizontal and vertical intensities, which do not change with the "
                             "device's heading (hand-held devices)."));
  form->addRow(tr("Components"), components_);
  connect(components_, &QComboBox::currentIndexChanged, this, &SlamParamsPanel::emitEdited);
  sequence_ = addInt(form, tr("Sequence length"),
                     tr("Readings per template, resampled by distance travelled (1 = a single reading, the "
                        "paper). Longer sequences are more distinctive."),
                     1, 50);
  form->addRow(new QLabel(tr("<b>Pose cells and experience map</b>"), this));
  cellSize_ = addDouble(form, tr("Cell size (m)"),
                        tr("Metres per pose cell in x and y; one step should move the packet at most one cell."), 0.05,
                        10.0, 2, 0.05);
  dimTh_ = addInt(form, tr("Pose cells \u03b8"), tr("Number of heading cells (36 = 10\u00b0 each, RatSLAM default)."),
                  4, 360);
  expThreshold_ = addDouble(form, tr("Experience threshold (cells)"),
                            tr("A new experience when the pose-cell estimate moves further than this from the "
                               "current experience (x, y and \u03b8 cells combined). RatSLAM default: 2."),
                            0.1, 50.0, 1, 0.5);
  correction_ = addDouble(form, tr("Map correction"),
                          tr("Share of each link's error corrected per relaxation pass of the experience map. "
                             "RatSLAM default: 0.5."),
                          0.0, 1.0, 2, 0.05);
  loops_ = addInt(form, tr("Relaxation passes"),
                  tr("Relaxation passes over all links after every change of the map. RatSLAM default: 10."), 0, 1000);
  setParams(RatSlamParams{});
}

QDoubleSpinBox* SlamParamsPanel::addDouble(QFormLayout* form, const QString& label, const QString& tip, double lo,
                                           double hi, int decimals, double step) {
  auto* s = new QDoubleSpinBox(this);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  form->addRow(label, s);
  if (auto* l = form->labelForField(s)) l->setToolTip(tip);
  connect(s, &QDoubleSpinBox::valueChanged, this, &SlamParamsPanel::emitEdited);
  return s;
}

QSpinBox* SlamParamsPanel::addInt(QFormLayout* form, const QString& label, const QString& tip, int lo, int hi,
                                  int step) {
  auto* s = new QSpinBox(this);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  form->addRow(label, s);
  if (auto* l = form->labelForField(s)) l->setToolTip(tip);
  connect(s, &QSpinBox::valueChanged, this, &SlamParamsPanel::emitEdited);
  return s;
}

void SlamParamsPanel::setParams(const RatSlamParams& p) {
  loading_ = true;
  base_ = p;
  threshold_->setValue(p.local_view.match_threshold);
  recency_->setValue(p.local_view.recency_samples);
  dimXy_->setValue(p.pose_cells.dim_xy);
  inject_->setValue(p.pose_cells.vt_inject_energy);
  sigma_->setValue(p.local_view.sigma_ut);
  components_->setCurrentIndex(components_->findData(int(p.local_view.components)));
  sequence_->setValue(p.local_view.sequence_length);
  cellSize_->setValue(p.pose_cells.cell_size_m);
  dimTh_->setValue(p.pose_cells.dim_th);
  expThreshold_->setValue(p.experience_map.delta_pc_threshold);
  correction_->setValue(p.experience_map.correction);
  loops_->setValue(p.experience_map.loops);
  loading_ = false;
}

RatSlamParams SlamParamsPanel::params() const {
  RatSlamParams p = base_;
  p.local_view.match_threshold = threshold_->value();
  p.local_view.recency_samples = recency_->value();
  p.pose_cells.dim_xy = dimXy_->value();
  p.pose_cells.vt_inject_energy = inject_->value();
  p.local_view.sigma_ut = sigma_->value();
  p.local_view.components = static_cast<ViewComponents>(components_->currentData().toInt());
  p.local_view.sequence_length = sequence_->value();
  p.pose_cells.cell_size_m = cellSize_->value();
  p.pose_cells.dim_th = dimTh_->value();
  p.experience_map.delta_pc_threshold = expThreshold_->value();
  p.experience_map.correction = correction_->value();
  p.experience_map.loops = loops_->value();
  return p;
}

void SlamParamsPanel::emitEdited() {
  if (!loading_) emit paramsEdited(params());
}

}  // namespace lodestone::app

#include "experiments/families/kit/confusion.h"

namespace perceptbench::experiments::kit {

reports::ConfusionMatrixFigure ConfusionFigure(const std::string& id, const std::string& title,
                                               const std::vector<std::string>& labels, const RowRefs& rows,
                                               const LabelField& truth, const LabelField& predicted) {
  reports::ConfusionMatrixFigure fig;
  fig.id = id;
  fig.title = title;
  fig.labels = labels;
  fig.labels.push_back("(none)");
  fig.counts.assign(fig.labels.size(), std::vector<double>(fig.labels.size(), 0.0));
  auto index = [&](const std::string& l) {
    for (size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == l) return i;
    }
    return labels.size();
  };
  for (const reports::ResultRow* r : rows) {
    if (!truth.Has(*r)) continue;
    const bool answered = r->status == reports::RowStatus::kOk && predicted.Has(*r);
    fig.counts[index(truth.Get(*r))][index(answered ? predicted.Get(*r) : "")] += 1.0;
  }
  return fig;
}

}  // namespace perceptbench::experiments::kit

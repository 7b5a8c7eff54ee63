// The trainer of a ModelKind (trainer.hpp).
#include "trainer.hpp"

namespace gopla::nn {

std::unique_ptr<Trainer> make_trainer(ModelKind model, const TrainerInputs& inputs) {
  switch (model) {
    case ModelKind::Mapper:
      return make_mapper_trainer(inputs);
    case ModelKind::Recogniser:
      return make_recogniser_trainer(inputs);
    case ModelKind::Planner:
      break;
  }
  return make_planner_trainer(inputs);  // the planner, as for any value outside the enum
}

}  // namespace gopla::nn

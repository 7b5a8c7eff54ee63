// The loss curves of `gopla train` as a PNG: train and validation loss per
// epoch from the CSV log that gopla::nn::train() writes (gopla::nn::log_path),
// redrawn after every epoch so a long run can be watched.
#pragma once

#include <filesystem>
#include <string>

namespace gopla::app {

// Reads `csv` (header `epoch,train_loss,val_loss,...`, one row per epoch; an
// empty or `nan` loss is a missing point) and writes the plot to `png`,
// replacing it atomically. Throws InputError naming the file and line for a
// malformed log, Error when the image cannot be written.
void write_training_plot(const std::filesystem::path& csv, const std::filesystem::path& png,
                         const std::string& title);

}  // namespace gopla::app

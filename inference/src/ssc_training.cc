// One of the three translation units of Foresight's libraries that include libtorch: the
// trainer behind `foresight train` (UNet2d, or PALNet fine-tuning).
#include "foresight/inference/ssc_training.h"

#include <chrono>
#include <limits>
#include <cmath>
#include <optional>
#include <numeric>
#include <sstream>

#include "foresight/common/check.h"
#include "foresight/common/random.h"
#include "foresight/inference/ssc_evaluation.h"
#include "palnet_module.h"
#include "unet2d_module.h"

namespace foresight {

void SscTrainConfig::validate(const std::string& prefix) const {
  if (model != "unet2d" && model != "palnet") {
    throwInvalid(prefix + ".model", "'" + model + "' is not a trainable network; allowed: unet2d, palnet");
  }
  if (model == "palnet" && mirror_augmentation) {
    throwInvalid(prefix + ".mirror_augmentation",
                 "must be false for palnet (its fine TSDF is encoded from the stored depth "
                 "image, which is not mirrored)");
  }
  requireInRange(prefix + ".width", width, 4, 512);
  if (optimizer != "adam" && optimizer != "sgd") {
    throwInvalid(prefix + ".optimizer", "'" + optimizer + "' is not an optimizer; allowed: adam, sgd");
  }
  requireInRange(prefix + ".learning_rate", learning_rate, 1e-8, 10.0);
  requireInRange(prefix + ".momentum", momentum, 0.0, 0.999);
  requireInRange(prefix + ".weight_decay", weight_decay, 0.0, 1.0);
  requireInRange(prefix + ".epochs", epochs, 1, 100000);
  requireInRange(prefix + ".batch_size", batch_size, 1, 1024);
  requireInRange(prefix + ".lr_step_epochs", lr_step_epochs, 1, 100000);
  requireInRange(prefix + ".lr_gamma", lr_gamma, 1e-6, 1.0);
  requireInRange(prefix + ".empty_weight", empty_weight, 1e-4, 100.0);
  requireInRange(prefix + ".num_threads", num_threads, 1, 256);
  requireInRange(prefix + ".log_every_steps", log_every_steps, 0, 1000000);
}

namespace {

constexpr size_t kVoxels = size_t(kSscCoarseCount);
// Per epoch in the checkpoint: learning rate, mean loss, wall seconds.
constexpr int64_t kEpochFields = 3;
// Confusion as int64: evaluated, sc tp/fp/fn, then tp, fp, fn, truth per class.
constexpr int64_t kConfusionFields = 4 + 4 * kNumSemanticClasses;

std::vector<int64_t> confusionToVector(const SscConfusion& c) {
  std::vector<int64_t> v = {c.evaluated, c.sc_tp, c.sc_fp, c.sc_fn};
  for (const auto* a : {&c.tp, &c.fp, &c.fn, &c.truth}) v.insert(v.end(), a->begin(), a->end());
  return v;
}

SscConfusion confusionFromVector(const int64_t* v) {
  SscConfusion c;
  c.evaluated = v[0];
  c.sc_tp = v[1];
  c.sc_fp = v[2];
  c.sc_fn = v[3];
  int64_t k = 4;
  for (auto* a : {&c.tp, &c.fp, &c.fn, &c.truth}) {
    for (auto& x : *a) x = v[k++];
  }
  return c;
}

// Everything that shapes the optimisation; a resumed run must match it. The epoch count is not
// part of it: a finished run may be resumed with more epochs (the schedule depends on the index).
std::string fingerprint(const SscTrainConfig& c, size_t train_samples, size_t val_samples) {
  std::ostringstream s;
  s.precision(17);
  s << c.model << ' ' << c.width << ' ' << c.optimizer << ' ' << c.learning_rate << ' ' << c.momentum << ' '
    << c.weight_decay << ' ' << c.batch_size << ' ' << c.lr_step_epochs << ' '
    << c.lr_gamma << ' ' << c.empty_weight << ' ' << c.frequency_weighting << ' '
    << c.mirror_augmentation << ' ' << c.seed << ' ' << c.init_weights << ' ' << train_samples
    << ' ' << val_samples;
  return s.str();
}

torch::Tensor stackVolumes(const std::vector<SscSample>& samples,
                           std::vector<uint8_t> SscSample::*field) {
  torch::Tensor t = torch::empty(
      {int64_t(samples.size()), kSscCoarseDims[0], kSscCoarseDims[1], kSscCoarseDims[2]},
      torch::kUInt8);
  uint8_t* p = t.data_ptr<uint8_t>();
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::vector<uint8_t>& v = samples[i].*field;
    FORESIGHT_CHECK(v.size() == kVoxels, "sample volume has the wrong size");
    std::copy(v.begin(), v.end(), p + i * kVoxels);
  }
  return t;
}

std::array<double, kNumSemanticClasses> classWeights(const SscTrainConfig& c,
                                                     const torch::Tensor& labels) {
  const torch::Tensor counts = torch::bincount(labels.reshape({-1}).to(torch::kInt64), {}, 256);
  std::array<double, kNumSemanticClasses> w{};
  w.fill(1.0);
  w[0] = c.empty_weight;
  if (!c.frequency_weighting) return w;
  double total = 0;
  for (int k = 0; k < kNumSemanticClasses; ++k) total += double(counts[k].item<int64_t>());
  std::array<double, kNumSemanticClasses> f{};
  std::vector<double> present;
  for (int k = 1; k < kNumSemanticClasses; ++k) {
    f[size_t(k)] = double(counts[k].item<int64_t>()) / std::max(1.0, total);
    if (f[size_t(k)] > 0) present.push_back(f[size_t(k)]);
  }
  if (present.empty()) return w;
  std::sort(present.begin(), present.end());
  const double median = present[present.size() / 2];
  for (int k = 1; k < kNumSemanticClasses; ++k) {
    const double fk = f[size_t(k)];
    w[size_t(k)] = fk > 0 ? std::clamp(std::sqrt(median / fk), 0.5, 4.0) : 1.0;
  }
  return w;
}

// Seeded Fisher–Yates with the project's counter-based hash (the same order on every platform).
std::vector<int64_t> epochOrder(uint64_t seed, int epoch, int64_t n) {
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (int64_t i = n - 1; i > 0; --i) {
    const int64_t j = int64_t(hash64(seed, uint64_t(epoch), uint64_t(i)) % uint64_t(i + 1));
    std::swap(order[size_t(i)], order[size_t(j)]);
  }
  return order;
}

void setLearningRate(torch::optim::Optimizer& opt, const std::string& kind, double lr) {
  for (auto& group : opt.param_groups()) {
    if (kind == "adam") {
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    } else {
      static_cast<torch::optim::SGDOptions&>(group.options()).lr(lr);
    }
  }
}

// What the training loop needs from a network: its module (parameters, train/eval mode,
// checkpoint archives), a forward pass over dataset samples and its weight file.
class TrainableNet {
 public:
  virtual ~TrainableNet() = default;
  virtual torch::nn::Module& module() = 0;
  /// Most samples one forward pass takes; a batch is split into passes of at most this many
  /// whose gradients add up.
  virtual int64_t maxPass() const = 0;
  /// Logits [n, 12, 60, 36, 60] of data.samples[idx[i]], mirrored along axis c where
  /// mirror[i].
  virtual torch::Tensor forward(const SscDataset& data, const std::vector<int64_t>& idx,
                                const std::vector<bool>& mirror) = 0;
  /// The bytes of the network's weight file (the format `ssc.weights` loads).
  virtual std::string weightBytes() = 0;
};

class Unet2dTrainable final : public TrainableNet {
 public:
  explicit Unet2dTrainable(const SscTrainConfig& c)
      : net_(c.init_weights.empty() ? unet2d::Unet2d(c.width) : unet2d::loadWeights(c.init_weights)) {
    if (net_->width() != c.width) {
      throw std::invalid_argument(c.init_weights + ": UNet2d width " +
                                  std::to_string(net_->width()) + ", train.width is " +
                                  std::to_string(c.width));
    }
  }
  torch::nn::Module& module() override { return *net_; }
  int64_t maxPass() const override { return std::numeric_limits<int64_t>::max(); }
  torch::Tensor forward(const SscDataset& data, const std::vector<int64_t>& idx,
                        const std::vector<bool>& mirror) override {
    std::vector<torch::Tensor> codes;
    for (size_t i = 0; i < idx.size(); ++i) {
      const torch::Tensor c = unet2d::codesTensor(data.samples[size_t(idx[i])].grid)[0];
      codes.push_back(mirror[i] ? c.flip({2}) : c);
    }
    return unet2d::logitsToVolume(net_->forward(unet2d::gridFeatures(torch::stack(codes))));
  }
  std::string weightBytes() override { return unet2d::weightBytes(net_); }

 private:
  unet2d::Unet2d net_;
};

// PALNet reads the fine TSDF and the pixel index, encoded from each sample's stored depth with
// the dataset's camera and encoder (as the pipeline encodes a frame); one sample per pass.
class PalnetTrainable final : public TrainableNet {
 public:
  explicit PalnetTrainable(const SscTrainConfig& c) {
    if (!c.init_weights.empty()) palnet::loadWeights(net_, c.init_weights);
  }
  torch::nn::Module& module() override { return *net_; }
  int64_t maxPass() const override { return 1; }
  torch::Tensor forward(const SscDataset& data, const std::vector<int64_t>& idx,
                        const std::vector<bool>& mirror) override {
    FORESIGHT_CHECK(idx.size() == 1 && !mirror[0], "PALNet passes take one unmirrored sample");
    const SscInput in =
        sampleInput(data.samples[size_t(idx[0])], data.manifest, SscInputKind::kFineTsdf);
    // Owned copies: autograd keeps the inputs until the backward pass, `in` dies here.
    const auto [depth, tsdf, position] = palnet::inputTensors(in);
    return net_->forward(depth.clone(), tsdf.clone(), position.clone());
  }
  std::string weightBytes() override { return palnet::weightBytes(net_); }

 private:
  palnet::Palnet net_;
};

std::unique_ptr<TrainableNet> makeTrainable(const SscTrainConfig& c) {
  if (c.model == "palnet") return std::make_unique<PalnetTrainable>(c);
  return std::make_unique<Unet2dTrainable>(c);
}

SscConfusion validate(TrainableNet& net, const SscDataset& val, int batch) {
  SscConfusion total;
  net.module().eval();
  torch::NoGradGuard no_grad;
  const int64_t n = int64_t(val.samples.size());
  const int64_t pass = std::min<int64_t>(batch, net.maxPass());
  std::vector<uint8_t> pred(kVoxels);
  for (int64_t b0 = 0; b0 < n; b0 += pass) {
    const int64_t b1 = std::min<int64_t>(n, b0 + pass);
    std::vector<int64_t> idx(size_t(b1 - b0));
    std::iota(idx.begin(), idx.end(), b0);
    const torch::Tensor arg =
        net.forward(val, idx, std::vector<bool>(idx.size(), false)).argmax(1).to(torch::kUInt8).contiguous();
    for (int64_t i = b0; i < b1; ++i) {
      const uint8_t* p = arg[i - b0].data_ptr<uint8_t>();
      pred.assign(p, p + kVoxels);
      const SscSample& s = val.samples[size_t(i)];
      total.add(pred, s.labels, s.eval_mask);
    }
  }
  net.module().train();
  return total;
}

std::string formatLog(const std::vector<SscTrainEpoch>& epochs) {
  std::ostringstream s;
  s.precision(6);
  s << "epoch,learning_rate,train_loss,val_sc_precision,val_sc_recall,val_sc_iou,val_miou,wall_s\n";
  for (const SscTrainEpoch& e : epochs) {
    s << e.epoch << ',' << e.learning_rate << ',' << e.train_loss << ','
      << e.validation.sc_precision << ',' << e.validation.sc_recall << ','
      << e.validation.sc_iou << ',' << e.validation.miou << ',' << e.wall_s << '\n';
  }
  return s.str();
}

}  // namespace

SscTrainResult trainSceneCompletion(const SscTrainConfig& config, const SscDataset& train,
                                    const SscDataset& val, TrainingRunStore& store, bool resume,
                                    const std::function<void(const std::string&)>& progress) {
  config.validate("train");
  if (train.samples.empty()) throw std::invalid_argument("train: the training split is empty");
  if (val.samples.empty()) throw std::invalid_argument("train: the validation split is empty");
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  torch::set_num_threads(config.num_threads);

  if (config.model == "palnet" && (!train.manifest.with_depth || !val.manifest.with_depth)) {
    throw std::invalid_argument(
        "train.model is palnet, but the dataset stores no depth images, which PALNet's encoder "
        "needs (regenerate it with `foresight dataset --with-depth`)");
  }
  const torch::Tensor labels = stackVolumes(train.samples, &SscSample::labels);

  SscTrainResult result;
  result.class_weights = classWeights(config, labels);
  std::vector<float> wv(result.class_weights.begin(), result.class_weights.end());
  const torch::Tensor weight = torch::tensor(wv, torch::kFloat32);

  torch::manual_seed(config.seed);
  const std::unique_ptr<TrainableNet> trainable = makeTrainable(config);
  TrainableNet& net = *trainable;
  std::unique_ptr<torch::optim::Optimizer> opt;
  if (config.optimizer == "adam") {
    opt = std::make_unique<torch::optim::Adam>(
        net.module().parameters(),
        torch::optim::AdamOptions(config.learning_rate).weight_decay(config.weight_decay));
  } else {
    opt = std::make_unique<torch::optim::SGD>(
        net.module().parameters(), torch::optim::SGDOptions(config.learning_rate)
                                       .momentum(config.momentum)
                                       .weight_decay(config.weight_decay));
  }

  const std::string print = fingerprint(config, train.samples.size(), val.samples.size());
  const std::string checkpoint = store.describe("checkpoint.pt");
  std::vector<std::vector<int64_t>> confusions;
  int start_epoch = 1;
  if (resume) {
    const std::optional<std::string> stored_bytes = store.readCheckpoint();
    if (!stored_bytes) throw std::invalid_argument(checkpoint + ": no checkpoint to resume from");
    torch::serialize::InputArchive in;
    try {
      std::istringstream bytes(*stored_bytes);
      in.load_from(bytes);
    } catch (const std::exception& e) {
      std::string what = e.what();
      throw std::invalid_argument(checkpoint + ": not a readable checkpoint (" +
                                  what.substr(0, what.find('\n')) + ")");
    }
    c10::IValue stored;
    in.read("fingerprint", stored);
    if (!stored.isString() || stored.toStringRef() != print) {
      throw std::invalid_argument(checkpoint +
                                  ": written with another training config or dataset; resume "
                                  "needs the same ones (or start a new --out folder)");
    }
    torch::serialize::InputArchive model_archive, opt_archive;
    in.read("model", model_archive);
    in.read("optimizer", opt_archive);
    net.module().load(model_archive);
    opt->load(opt_archive);
    torch::Tensor epochs_t, confusion_t, best_t;
    in.read("epochs", epochs_t);
    in.read("confusions", confusion_t);
    in.read("best_epoch", best_t);
    const int64_t done = epochs_t.size(0);
    for (int64_t e = 0; e < done; ++e) {
      SscTrainEpoch ep;
      ep.epoch = int(e + 1);
      ep.learning_rate = epochs_t[e][0].item<double>();
      ep.train_loss = epochs_t[e][1].item<double>();
      ep.wall_s = epochs_t[e][2].item<double>();
      const torch::Tensor row = confusion_t[e].contiguous();
      confusions.emplace_back(row.data_ptr<int64_t>(), row.data_ptr<int64_t>() + kConfusionFields);
      ep.validation = scoreSsc(confusionFromVector(confusions.back().data()));
      result.epochs.push_back(ep);
    }
    result.best_epoch = int(best_t.item<int64_t>());
    if (result.best_epoch > 0) {
      result.best_validation = result.epochs[size_t(result.best_epoch - 1)].validation;
    }
    start_epoch = int(done) + 1;
    say("resumed from " + checkpoint + " after epoch " + std::to_string(done));
  }

  const int64_t n = labels.size(0);
  const int64_t steps = (n + config.batch_size - 1) / config.batch_size;
  const auto ce = torch::nn::functional::CrossEntropyFuncOptions().weight(weight).ignore_index(
      kUnknownLabel);
  net.module().train();
  for (int epoch = start_epoch; epoch <= config.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    const double lr =
        config.learning_rate * std::pow(config.lr_gamma, double((epoch - 1) / config.lr_step_epochs));
    setLearningRate(*opt, config.optimizer, lr);
    const std::vector<int64_t> order = epochOrder(config.seed, epoch, n);
    double loss_sum = 0;
    for (int64_t s = 0; s < steps; ++s) {
      const int64_t b0 = s * config.batch_size;
      const int64_t b1 = std::min<int64_t>(n, b0 + config.batch_size);
      std::vector<int64_t> idx;
      std::vector<bool> mirror;
      std::vector<torch::Tensor> bl;
      for (int64_t i = b0; i < b1; ++i) {
        const int64_t k = order[size_t(i)];
        const bool m = config.mirror_augmentation &&
                       (hash64(config.seed ^ 0x6d6972726f72ULL, uint64_t(epoch), uint64_t(k)) & 1);
        idx.push_back(k);
        mirror.push_back(m);
        bl.push_back(m ? labels[k].flip({2}) : labels[k]);
      }
      const torch::Tensor y = torch::stack(bl).to(torch::kInt64);
      opt->zero_grad();
      torch::Tensor loss;
      const int64_t pass = std::min<int64_t>(b1 - b0, net.maxPass());
      if (pass == b1 - b0) {
        loss = torch::nn::functional::cross_entropy(net.forward(train, idx, mirror), y, ce);
        loss.backward();
      } else {
        // Passes of a few samples: each pass's summed weighted loss over the batch's total
        // weight, so the gradients add up to those of the batch's weighted mean.
        const torch::Tensor known = y != int64_t(kUnknownLabel);
        const torch::Tensor denom =
            weight.index({y.masked_select(known)}).to(torch::kFloat64).sum();
        loss = torch::zeros({}, torch::kFloat64);
        for (int64_t p0 = 0; p0 < b1 - b0; p0 += pass) {
          const int64_t p1 = std::min<int64_t>(b1 - b0, p0 + pass);
          const std::vector<int64_t> pi(idx.begin() + p0, idx.begin() + p1);
          const std::vector<bool> pm(mirror.begin() + p0, mirror.begin() + p1);
          const torch::Tensor part =
              torch::nn::functional::cross_entropy(
                  net.forward(train, pi, pm), y.slice(0, p0, p1),
                  torch::nn::functional::CrossEntropyFuncOptions(ce).reduction(torch::kSum)) /
              denom.to(torch::kFloat32);
          part.backward();
          loss += part.detach().to(torch::kFloat64);
        }
      }
      opt->step();
      const double l = loss.item<double>();
      loss_sum += l;
      if (config.log_every_steps > 0 && (s + 1) % config.log_every_steps == 0) {
        const double sec =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ostringstream line;
        line.precision(4);
        line << "epoch " << epoch << "/" << config.epochs << " step " << (s + 1) << "/" << steps
             << " loss " << std::fixed << l << " (" << std::setprecision(1)
             << double(b1) / sec << " samples/s)";
        say(line.str());
      }
    }
    const SscConfusion vc = validate(net, val, config.batch_size);
    SscTrainEpoch ep;
    ep.epoch = epoch;
    ep.learning_rate = lr;
    ep.train_loss = loss_sum / double(steps);
    ep.validation = scoreSsc(vc);
    ep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.epochs.push_back(ep);
    confusions.push_back(confusionToVector(vc));
    const bool best = result.best_epoch == 0 || ep.validation.miou > result.best_validation.miou;
    if (best) {
      result.best_epoch = epoch;
      result.best_validation = ep.validation;
      store.writeWeights("best.pt", net.weightBytes());
    }
    store.writeWeights("last.pt", net.weightBytes());

    // Checkpoint: written beside the target and renamed, so an interruption leaves the last one.
    torch::serialize::OutputArchive out, model_archive, opt_archive;
    net.module().save(model_archive);
    opt->save(opt_archive);
    out.write("fingerprint", c10::IValue(print));
    out.write("model", model_archive);
    out.write("optimizer", opt_archive);
    torch::Tensor epochs_t = torch::empty({int64_t(result.epochs.size()), kEpochFields}, torch::kFloat64);
    torch::Tensor confusion_t =
        torch::empty({int64_t(confusions.size()), kConfusionFields}, torch::kInt64);
    for (size_t e = 0; e < result.epochs.size(); ++e) {
      epochs_t[int64_t(e)][0] = result.epochs[e].learning_rate;
      epochs_t[int64_t(e)][1] = result.epochs[e].train_loss;
      epochs_t[int64_t(e)][2] = result.epochs[e].wall_s;
      for (int64_t k = 0; k < kConfusionFields; ++k) confusion_t[int64_t(e)][k] = confusions[e][size_t(k)];
    }
    out.write("epochs", epochs_t);
    out.write("confusions", confusion_t);
    out.write("best_epoch", torch::tensor(int64_t(result.best_epoch)));
    std::ostringstream checkpoint_bytes;
    out.save_to(checkpoint_bytes);
    store.writeCheckpoint(checkpoint_bytes.str());
    store.writeLog(formatLog(result.epochs));

    std::ostringstream line;
    line.precision(1);
    line << std::fixed << "epoch " << epoch << "/" << config.epochs << ": loss "
         << std::setprecision(4) << ep.train_loss << std::setprecision(1) << ", validation SC IoU "
         << 100 * ep.validation.sc_iou << ", mIoU " << 100 * ep.validation.miou << " ("
         << ep.wall_s << " s)" << (best ? " best" : "");
    say(line.str());
  }
  return result;
}

}  // namespace foresight

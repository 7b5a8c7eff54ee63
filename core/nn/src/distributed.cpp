// c10d Gloo process group of `gopla train` (distributed.hpp).
#include "distributed.hpp"

// Debian's libtorch is built with the Gloo backend; its header hides it behind this macro.
#define USE_C10D_GLOO 1
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <cstdlib>
#include <string>

#include "gopla/kernel/error.hpp"

namespace gopla::nn {

struct Distributed::Group {
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

namespace {

int integer_variable(const char* name, int fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 65535)
    throw InputError(std::string(name) + "=" + text + ": expected a whole number");
  return static_cast<int>(value);
}

}  // namespace

Distributed Distributed::from_environment() {
  Distributed d;
  d.world_ = std::max(1, integer_variable("WORLD_SIZE", 1));
  d.rank_ = integer_variable("RANK", 0);
  if (d.world_ == 1) return d;
  if (d.rank_ >= d.world_)
    throw InputError("RANK=" + std::to_string(d.rank_) +
                     " is not below WORLD_SIZE=" + std::to_string(d.world_));
  const char* address = std::getenv("MASTER_ADDR");
  const std::string host = address != nullptr && *address != '\0' ? address : "127.0.0.1";
  const int port = integer_variable("MASTER_PORT", 29500);
  try {
    c10d::TCPStoreOptions options;
    options.port = static_cast<std::uint16_t>(port);
    options.isServer = d.rank_ == 0;
    options.numWorkers = static_cast<std::size_t>(d.world_);
    options.timeout = std::chrono::seconds(120);
    d.group_ = std::make_unique<Group>();
    d.group_->store = c10::make_intrusive<c10d::TCPStore>(host, options);
    auto gloo = c10d::ProcessGroupGloo::Options::create();
    // Gloo binds each rank to an address of its own machine: the interface in
    // GLOO_SOCKET_IFNAME when set, else MASTER_ADDR on rank 0 and the address of
    // the hostname elsewhere (set GLOO_SOCKET_IFNAME where that is 127.0.1.1).
    const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
    if (interface != nullptr && *interface != '\0')
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(interface));
    else if (d.rank_ == 0)
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname(host));
    else
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    gloo->timeout = std::chrono::seconds(300);
    d.group_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(d.group_->store, d.rank_, d.world_, gloo);
  } catch (const std::exception& e) {
    throw Error("distributed training: cannot form the group of " + std::to_string(d.world_) + " at " + host +
                ":" + std::to_string(port) + " as rank " + std::to_string(d.rank_) + ": " + e.what());
  }
  return d;
}

Distributed::~Distributed() = default;
Distributed::Distributed(Distributed&&) noexcept = default;
Distributed& Distributed::operator=(Distributed&&) noexcept = default;

void Distributed::average_gradients(const std::vector<torch::Tensor>& parameters) {
  if (world_ == 1) return;
  std::vector<torch::Tensor> grads;
  for (const auto& p : parameters)
    grads.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}));
  std::vector<torch::Tensor> flat{torch::cat(grads)};
  group_->group->allreduce(flat)->wait();
  flat[0].div_(world_);
  int64_t offset = 0;
  for (const auto& p : parameters) {
    const int64_t n = p.numel();
    if (p.grad().defined()) p.mutable_grad().copy_(flat[0].narrow(0, offset, n).view_as(p));
    offset += n;
  }
}

double Distributed::mean(double value) {
  if (world_ == 1) return value;
  std::vector<torch::Tensor> t{torch::tensor({value}, torch::kFloat64)};
  group_->group->allreduce(t)->wait();
  return t[0].item<double>() / world_;
}

double Distributed::broadcast(double value) {
  if (world_ == 1) return value;
  std::vector<torch::Tensor> t{torch::tensor({value}, torch::kFloat64)};
  group_->group->broadcast(t)->wait();
  return t[0].item<double>();
}

}  // namespace gopla::nn

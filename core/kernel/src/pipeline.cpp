// Pipeline: building stage objects from a resolved graph, and the executor.
#include "gopla/kernel/pipeline.hpp"

#include <functional>
#include <mutex>

#include <nlohmann/json.hpp>

#include "resolved_pipeline.hpp"

namespace gopla {

namespace {
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
}  // namespace

struct Pipeline::Impl {
  // Copies of the plugin records the graph points at, so that a pipeline does
  // not depend on the registry outliving it. Declared first, destroyed last:
  // they hold library handles too.
  std::vector<std::unique_ptr<const RegisteredPlugin>> plugins;
  detail::ResolvedPipeline graph;
  std::vector<std::shared_ptr<PluginObject>> objects;  // one per stage, execution order
  std::vector<Stage*> stages;
  // Slot storage: sources first, then each stage's outputs, in a fixed layout
  // so that the StageIO objects built once stay valid across runs.
  std::vector<Payload> slots;
  std::vector<std::size_t> first_output;  // per stage, index into slots
  std::vector<StageIO> ios;
  std::mutex run_mutex;
};

Pipeline::Pipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;
Pipeline::~Pipeline() = default;

namespace {

PipelineSpec parse(const std::filesystem::path* file, const std::string* yaml, const std::string& name,
                   const LoadOptions& options, Diagnostics& diagnostics) {
  PipelineSpec spec = file != nullptr
                          ? parse_pipeline_file(*file, diagnostics)
                          : parse_pipeline_string(*yaml, name, std::filesystem::current_path(), diagnostics);
  apply_overrides(spec, options.overrides, diagnostics);
  return spec;
}

// Constructs every stage and cost term of `graph`. A constructor's exception
// propagates as it is; with `report`, it becomes an error at the stage's or
// cost term's place in the file instead, and nothing is returned (validation:
// a plugin that refuses its parameters fails `gopla validate`, not the first run).
std::unique_ptr<Pipeline::Impl> build(const Registry& registry, detail::ResolvedPipeline graph,
                                      Diagnostics* report = nullptr) {
  auto impl = std::make_unique<Pipeline::Impl>();
  impl->graph = std::move(graph);
  auto own = [&](const RegisteredPlugin*& plugin) {
    impl->plugins.push_back(std::make_unique<const RegisteredPlugin>(*plugin));
    plugin = impl->plugins.back().get();
  };
  std::function<void(std::vector<detail::ResolvedNested>&)> own_nested = [&](auto& nested) {
    for (auto& n : nested) {
      if (n.plugin != nullptr) own(n.plugin);
      own_nested(n.nested);
    }
  };
  for (auto& s : impl->graph.stages) {
    own(s.plugin);
    for (auto& c : s.costs) own(c.plugin);
    own_nested(s.nested);
  }
  const auto& g = impl->graph;

  std::size_t slot_count = g.sources.size();
  for (const auto& s : g.stages) {
    impl->first_output.push_back(slot_count);
    slot_count += s.plugin->descriptor.outputs.size();
  }
  impl->slots.resize(slot_count);

  for (std::size_t i = 0; i < g.stages.size(); ++i) {
    const auto& s = g.stages[i];
    StageConfig config{s.id, s.plugin->descriptor.name, s.params, {}};
    // The constructor's exception, or null with `report` (the error recorded there).
    auto create = [&](const RegisteredPlugin& plugin, const StageConfig& cfg,
                      const SourceLocation& where) -> std::shared_ptr<PluginObject> {
      if (report == nullptr) return registry.create(plugin, cfg);
      try {
        return registry.create(plugin, cfg);
      } catch (const std::exception& e) {
        report->error(where, e.what());
        return nullptr;
      }
    };
    for (const auto& c : s.costs) {
      StageConfig cost_config{s.id + "." + c.id, c.plugin->descriptor.name, c.params, {}};
      auto object = create(*c.plugin, cost_config, c.where);
      if (object == nullptr) return nullptr;
      config.costs.push_back({c.id, c.plugin->descriptor.name, c.weight, c.enabled, std::move(object)});
    }
    // Nested stages before their owner, innermost first: each is handed to the one that declares its slot.
    std::function<bool(const std::string&, const std::vector<detail::ResolvedNested>&,
                       std::vector<NestedBinding>&)>
        make_nested = [&](const std::string& owner_id, const auto& nested, auto& bindings) {
          for (const auto& n : nested) {
            if (n.plugin == nullptr) {
              bindings.push_back({n.slot, {}, nullptr});
              continue;
            }
            StageConfig nested_config{owner_id + "." + n.slot, n.plugin->descriptor.name, n.params, {}};
            if (!make_nested(nested_config.id, n.nested, nested_config.nested)) return false;
            auto object = create(*n.plugin, nested_config, n.where);
            if (object == nullptr) return false;
            bindings.push_back({n.slot, n.plugin->descriptor.name, std::move(object)});
          }
          return true;
        };
    if (!make_nested(s.id, s.nested, config.nested)) return nullptr;
    auto object = create(*s.plugin, config, s.where);
    if (object == nullptr) return nullptr;
    auto* stage = dynamic_cast<Stage*>(object.get());
    if (stage == nullptr) {
      throw Error("stage '" + s.id + "' (plugin " + s.plugin->descriptor.name +
                  "): the plugin's object is not a gopla::Stage");
    }
    impl->stages.push_back(stage);
    impl->objects.push_back(std::move(object));

    std::vector<StageIO::Slot> in, out;
    for (const auto& w : s.inputs) {
      Payload* p = nullptr;
      if (w.connected && w.producer < 0) {
        for (std::size_t k = 0; k < g.sources.size(); ++k) {
          if (g.sources[k].name == w.producer_port) p = &impl->slots[k];
        }
      } else if (w.connected) {
        const auto& producer = g.stages[w.producer].plugin->descriptor.outputs;
        for (std::size_t k = 0; k < producer.size(); ++k) {
          if (producer[k].name == w.producer_port) p = &impl->slots[impl->first_output[w.producer] + k];
        }
      }
      in.push_back({w.port, p});
    }
    const auto& outs = s.plugin->descriptor.outputs;
    for (std::size_t k = 0; k < outs.size(); ++k) {
      out.push_back({outs[k].name, &impl->slots[impl->first_output[i] + k]});
    }
    impl->ios.emplace_back(std::move(in), std::move(out), s.plugin->library_handle);
  }
  return impl;
}

}  // namespace

Diagnostics Pipeline::validate_file(const Registry& registry, const std::filesystem::path& file,
                                    const LoadOptions& options) {
  Diagnostics diagnostics;
  PipelineSpec spec = parse(&file, nullptr, {}, options, diagnostics);
  if (!spec.stages.empty() || !diagnostics.has_errors()) {
    auto graph = detail::resolve(spec, registry, options.sources, diagnostics);
    if (!diagnostics.has_errors()) (void)build(registry, std::move(graph), &diagnostics);
  }
  return diagnostics;
}

Diagnostics Pipeline::validate_string(const Registry& registry, const std::string& yaml,
                                      const std::string& name, const LoadOptions& options) {
  Diagnostics diagnostics;
  PipelineSpec spec = parse(nullptr, &yaml, name, options, diagnostics);
  if (!spec.stages.empty() || !diagnostics.has_errors()) {
    auto graph = detail::resolve(spec, registry, options.sources, diagnostics);
    if (!diagnostics.has_errors()) (void)build(registry, std::move(graph), &diagnostics);
  }
  return diagnostics;
}

Pipeline Pipeline::load_file(const Registry& registry, const std::filesystem::path& file,
                             const LoadOptions& options) {
  Diagnostics diagnostics;
  PipelineSpec spec = parse(&file, nullptr, {}, options, diagnostics);
  auto graph = detail::resolve(spec, registry, options.sources, diagnostics);
  if (diagnostics.has_errors()) throw ValidationError(std::move(diagnostics));
  return Pipeline(build(registry, std::move(graph)));
}

Pipeline Pipeline::load_string(const Registry& registry, const std::string& yaml, const std::string& name,
                               const LoadOptions& options) {
  Diagnostics diagnostics;
  PipelineSpec spec = parse(nullptr, &yaml, name, options, diagnostics);
  auto graph = detail::resolve(spec, registry, options.sources, diagnostics);
  if (diagnostics.has_errors()) throw ValidationError(std::move(diagnostics));
  return Pipeline(build(registry, std::move(graph)));
}

const std::string& Pipeline::name() const {
  return impl_->graph.name;
}

std::vector<StageSummary> Pipeline::stages() const {
  std::vector<StageSummary> out;
  const auto& g = impl_->graph;
  for (const auto& s : g.stages) {
    StageSummary summary{
        s.id, s.plugin->descriptor.kind, s.plugin->descriptor.name, s.plugin->library, {}, {}, s.params};
    for (const auto& w : s.inputs) {
      std::string from = !w.connected     ? "(not connected)"
                         : w.producer < 0 ? std::string(detail::kCallerProducer) + "." + w.producer_port
                                          : g.stages[w.producer].id + "." + w.producer_port;
      summary.inputs.emplace_back(w.port, from);
    }
    for (const auto& c : s.costs) {
      summary.costs.push_back(c.id + "(" + c.plugin->descriptor.name + ") x " + Value(c.weight).str() +
                              (c.enabled ? "" : " [disabled]"));
    }
    std::function<void(const std::string&, const std::vector<detail::ResolvedNested>&)> list_nested =
        [&](const std::string& prefix, const auto& nested) {
          for (const auto& n : nested) {
            summary.nested.push_back(
                {prefix + n.slot, n.plugin != nullptr ? n.plugin->descriptor.name : "", n.params});
            list_nested(prefix + n.slot + ".", n.nested);
          }
        };
    list_nested("", s.nested);
    out.push_back(std::move(summary));
  }
  return out;
}

namespace {

// Rethrows the exception in flight as the same class of error, named by the
// stage `who`: bad input stays bad input, an infeasible request stays one.
[[noreturn]] void rethrow_named(const std::string& who) {
  try {
    throw;
  } catch (const CancelledError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(who + ": " + e.what());
  } catch (const InfeasibleError& e) {
    throw InfeasibleError(e.reason(), who + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(who + " failed: " + e.what());
  } catch (...) {
    throw Error(who + " failed with an unknown exception");
  }
}

}  // namespace

RunResult Pipeline::run(const RunInputs& inputs, const RunOptions& options) {
  std::lock_guard<std::mutex> lock(impl_->run_mutex);
  auto& impl = *impl_;
  const auto& g = impl.graph;
  const auto start = Clock::now();
  std::optional<Clock::time_point> deadline;
  // A timeout past the clock's range is no deadline (start + timeout would overflow into the past).
  if (options.timeout && *options.timeout < std::chrono::duration_cast<std::chrono::milliseconds>(
                                                Clock::time_point::max() - start))
    deadline = start + *options.timeout;

  for (auto& slot : impl.slots) slot = Payload();
  for (std::size_t k = 0; k < g.sources.size(); ++k) {
    const PortSpec& source = g.sources[k];
    auto it = inputs.find(source.name);
    if (it == inputs.end() || it->second.empty()) {
      if (source.required) throw InputError("the request lacks '" + source.name + "' (" + source.type + ")");
      continue;
    }
    if (it->second.type() != source.type) {
      throw InputError("request input '" + source.name + "' must be " + source.type + ", got " +
                       std::string(it->second.type()));
    }
    impl.slots[k] = it->second;
  }

  RunResult result;
  result.pipeline = g.name;
  // Moves the outputs of the first `count` stages into the result.
  auto collect_outputs = [&](std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      const auto& outs = g.stages[i].plugin->descriptor.outputs;
      for (std::size_t k = 0; k < outs.size(); ++k) {
        Payload& p = impl.slots[impl.first_output[i] + k];
        if (!p.empty()) result.outputs.emplace_back(g.stages[i].id + "." + outs[k].name, std::move(p));
      }
    }
  };
  result.timings.reserve(g.stages.size());
  for (std::size_t i = 0; i < g.stages.size(); ++i) {
    const auto& s = g.stages[i];
    RunContext ctx(s.id, options.cancel, deadline, &impl.ios[i]);
    ctx.check();
    const std::string who =
        "stage '" + s.id + "' (" + s.plugin->descriptor.kind + " " + s.plugin->descriptor.name + ")";
    const auto stage_start = Clock::now();
    try {
      impl.stages[i]->run(impl.ios[i], ctx);
    } catch (...) {
      if (options.partial != nullptr) {  // what the earlier stages made, for the caller's report
        result.total_milliseconds = ms_since(start);
        collect_outputs(i);
        *options.partial = std::move(result);
        for (auto& slot : impl.slots) slot = Payload();
      }
      rethrow_named(who);
    }
    result.timings.push_back(
        {s.id, s.plugin->descriptor.kind, s.plugin->descriptor.name, ms_since(stage_start)});
  }
  result.total_milliseconds = ms_since(start);
  collect_outputs(g.stages.size());
  for (auto& slot : impl.slots) slot = Payload();  // the result owns the values now
  return result;
}

const Payload* RunResult::find(std::string_view key) const {
  for (const auto& [name, payload] : outputs) {
    if (name == key) return &payload;
  }
  return nullptr;
}

const Payload* RunResult::find_type(std::string_view type) const {
  const Payload* found = nullptr;
  for (const auto& [key, payload] : outputs) {
    if (payload.type() == type) found = &payload;
  }
  return found;
}

nlohmann::json RunResult::to_json() const {
  nlohmann::json j;
  j["pipeline"] = pipeline;
  nlohmann::json timing = nlohmann::json::array();
  for (const auto& t : timings) {
    timing.push_back({{"stage", t.id}, {"kind", t.kind}, {"plugin", t.plugin}, {"ms", t.milliseconds}});
  }
  j["timings"] = timing;
  j["total_ms"] = total_milliseconds;
  nlohmann::json outs = nlohmann::json::object();
  for (const auto& [key, payload] : outputs) {
    nlohmann::json v;
    payload.to_json(v);
    outs[key] = {{"type", std::string(payload.type())}, {"value", v}};
  }
  j["outputs"] = outs;
  return j;
}

}  // namespace gopla

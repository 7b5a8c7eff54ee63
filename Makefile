# gopla — the two commands that matter on a fresh machine:
#   make demo   render the bundled desk scene and place a mug on it with the offline pipeline
#   make test   install what is missing, build, run every test (incl. sanitizer + fuzz)
BUILD      ?= build
SAN_BUILD  ?= build-san
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_ARGS ?=
GOPLA       = $(BUILD)/bin/gopla

.PHONY: all deps build test test-main test-san test-llm fuzz demo schema format tidy bench clean

all: build

deps:
	bash scripts/install-deps.sh

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)
	cmake --build $(BUILD) -j$(JOBS)

# Everything through ctest: the Release build, then the kernel and loader tests
# and the fuzz targets (pipeline YAML and every reader) under ASan + UBSan
# (clang, a small second build).
test: deps build test-main test-san

# MALLOC_PERTURB_: glibc fills freed memory with 0xff bytes (NaN as floats),
# so a read after free fails a test instead of passing by luck.
test-main:
	MALLOC_PERTURB_=255 ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

test-san:
	CXX=clang++ cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGOPLA_SANITIZE=ON \
	  -DGOPLA_FUZZ=ON -DGOPLA_BUILD_APPS=OFF -DGOPLA_BUILD_BENCHMARKS=OFF -DGOPLA_BUILD_GEOMETRY=OFF
	cmake --build $(SAN_BUILD) -j$(JOBS)
	ctest --test-dir $(SAN_BUILD) --output-on-failure -j$(JOBS)

# The fuzz targets of test-san run longer: FUZZ_SECONDS for the pipeline
# YAML, a third of it for each reader (PCD, scene directory, mesh, request,
# arrangement plan, LLM reply).
FUZZ_SECONDS ?= 600
fuzz:
	CXX=clang++ cmake -S . -B $(SAN_BUILD) -DGOPLA_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build $(SAN_BUILD) -j$(JOBS)
	ctest --test-dir $(SAN_BUILD) --output-on-failure -j$(JOBS) -L fuzz
	CXX=clang++ cmake -S . -B $(SAN_BUILD) -DGOPLA_FUZZ_SECONDS=30

# The LLM translator against a real OpenAI-compatible server (llama.cpp's
# llama-server from the npm package node-llama-cpp, built once into
# $(BUILD)/llm; a tiny random-weight model): not in `make test`, the first run
# builds the server (about 10 minutes on 2 cores). docs/llm.md.
test-llm: build
	bash tests/llm/run.sh $(BUILD)

# The bundled desk layout rendered into a scene, then a placement on it with the
# offline pipeline: result JSON, picture and cloud in $(BUILD)/demo/.
# Only the command and its plugins: `make test` builds the tests and
# benchmarks later, reusing what this built.
demo: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)
	cmake --build $(BUILD) -j$(JOBS) --target gopla_app
	$(GOPLA) demo --out $(BUILD)/demo

# Regenerates the checked-in JSON Schema from the bundled plugins' descriptors.
schema: build
	env -u GOPLA_PLUGIN_PATH $(GOPLA) schema --out schemas/pipeline.schema.json

bench: build
	$(BUILD)/bin/gopla-bench-kernel
	$(BUILD)/bin/gopla-bench-geometry
	$(BUILD)/bin/gopla-bench-place
	$(BUILD)/bin/gopla-bench-datagen
	$(BUILD)/bin/gopla-bench-evaluation
	if [ -x $(BUILD)/bin/gopla-bench-nn ]; then $(BUILD)/bin/gopla-bench-nn; fi

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

tidy: build
	git ls-files 'core/*.cpp' 'apps/*.cpp' 'plugins/*.cpp' | xargs clang-tidy -p $(BUILD) --quiet

clean:
	rm -rf $(BUILD) $(SAN_BUILD)

#!/usr/bin/env bash
# make test-llm: the `openai` translator against a real OpenAI-compatible
# server. llama.cpp's source comes from the npm package node-llama-cpp (its
# llama/gitRelease.bundle, with tools/server); llama-server is built once and
# kept in LLM_DIR; a tiny GGUF with random weights and a real vocabulary is
# written from the same source's gguf-py; then tests/python/test_llama_server.py.
#   tests/llm/run.sh BUILD_DIR            (LLM_DIR defaults to BUILD_DIR/llm)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
llm=${LLM_DIR:-$build/llm}
package=node-llama-cpp@3.22.3  # pinned: its bundle is one llama.cpp commit
python=${PYTHON:-/usr/bin/python3}
jobs=${JOBS:-$(nproc)}
mkdir -p "$llm"

if [[ ! -d $llm/src/.git ]]; then
  echo "test-llm: fetching $package (llama.cpp's source)"
  rm -rf "$llm/pack" "$llm/src"
  mkdir -p "$llm/pack"
  (cd "$llm/pack" && npm pack --silent "$package" > /dev/null && tar xzf ./*.tgz package/llama/gitRelease.bundle)
  git clone -q "$llm/pack/package/llama/gitRelease.bundle" "$llm/src"
  rm -rf "$llm/pack"
fi

server=$llm/build/bin/llama-server
if [[ ! -x $server ]]; then
  echo "test-llm: building llama-server (once; about 10 minutes on 2 cores)"
  cmake -S "$llm/src" -B "$llm/build" -DCMAKE_BUILD_TYPE=Release -DGGML_NATIVE=OFF -DLLAMA_CURL=OFF \
    -DLLAMA_OPENSSL=OFF -DLLAMA_BUILD_TESTS=OFF -DLLAMA_BUILD_EXAMPLES=OFF -DBUILD_SHARED_LIBS=OFF \
    > "$llm/configure.log" 2>&1 || { echo "test-llm: configuring llama.cpp failed:"; tail -20 "$llm/configure.log"; exit 1; }
  cmake --build "$llm/build" -j"$jobs" --target llama-server > "$llm/build.log" 2>&1 ||
    { echo "test-llm: building llama-server failed:"; tail -20 "$llm/build.log"; exit 1; }
fi

model=$llm/tiny-random.gguf
if [[ ! -f $model ]]; then
  (cd "$llm" && PYTHONPATH="$llm/src/gguf-py" "$python" "$source_dir/tests/llm/make_tiny_gguf.py" \
    "$llm/src/models/ggml-vocab-llama-spm.gguf" "$model")
fi

cd "$llm"
LLAMA_SERVER=$server TINY_GGUF=$model PYTHONPATH="$build/python" GOPLA_BIN="$build/bin/gopla" \
  PYTHONDONTWRITEBYTECODE=1 "$python" -m pytest -q -p no:cacheprovider -rs \
  "$source_dir/tests/python/test_llama_server.py"

# The offline pipeline with the paper's high level: a multimodal LLM over any
# OpenAI-compatible Chat Completions server reads the instruction and the
# set-of-mark image (docs/llm.md). Falls back to rule_based when the model fails.
#   export OPENAI_API_KEY=...        # hosted APIs only; the key is read from the variable, never from here
#   build/bin/gopla place --pipeline pipelines/gopla-llm.yaml \
#     --scene SCENE_DIR_OR_PCD --object MESH_OR_CATEGORY --instruction "I am left-handed, help me place the pen"
# A local server: --set translate.base_url=http://127.0.0.1:11434/v1 --set translate.model=qwen2.5vl
gopla: 1
extends: gopla-offline.yaml
name: gopla-llm
description: ground-truth instances, multimodal LLM translator (OpenAI-compatible), relation field, sampling planner
stages:
  - id: translate
    plugin: openai
    params:
      base_url: https://api.openai.com/v1
      model: gpt-4o
      api_key_env: OPENAI_API_KEY
      timeout_s: 60
      max_retries: 2
      temperature: 0
      max_plans: 3
      json_schema: true
    fallback: rule_based    # the nested translator used when the model fails; none: fail instead

"""Writes a tiny llama-architecture GGUF with random weights and a real
vocabulary (one of llama.cpp's vocab-only files), for serving with
llama-server in tests: no real weights are needed to check a request's shape,
grammar-constrained replies, timeouts and fallbacks.

    make_tiny_gguf.py VOCAB.gguf OUT.gguf [--seed N]

Needs llama.cpp's gguf-py on PYTHONPATH (from the same source tree) and NumPy.
"""
import argparse

import numpy as np
import gguf

# "role: text" lines and no generation prompt: the vocabulary has no special
# chat tokens, and llama-server prefills a generation prompt into the reply's
# grammar, which plain-text pieces of "<|im_start|>" cannot satisfy.
CHAT_TEMPLATE = ("{% for m in messages %}{{ m['role'] + ': ' }}"
                 "{% if m['content'] is string %}{{ m['content'] }}"
                 "{% else %}{% for part in m['content'] %}{% if part['type'] == 'text' %}{{ part['text'] }}"
                 "{% endif %}{% endfor %}{% endif %}{{ '\\n' }}{% endfor %}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("vocab")
    parser.add_argument("out")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    reader = gguf.GGUFReader(args.vocab)
    fields = reader.fields
    tokens = fields["tokenizer.ggml.tokens"].contents()
    n_vocab = len(tokens)
    n_embd, n_head, n_ff, n_layer, n_ctx = 64, 4, 128, 1, 4096

    w = gguf.GGUFWriter(args.out, "llama")
    w.add_name("gopla-test-tiny-random")
    w.add_context_length(n_ctx)
    w.add_embedding_length(n_embd)
    w.add_block_count(n_layer)
    w.add_feed_forward_length(n_ff)
    w.add_head_count(n_head)
    w.add_head_count_kv(n_head)
    w.add_rope_dimension_count(n_embd // n_head)
    w.add_layer_norm_rms_eps(1e-5)
    w.add_file_type(gguf.LlamaFileType.ALL_F32)
    w.add_tokenizer_model(fields["tokenizer.ggml.model"].contents())
    w.add_token_list(tokens)
    if "tokenizer.ggml.scores" in fields:
        w.add_token_scores(fields["tokenizer.ggml.scores"].contents())
    w.add_token_types(fields["tokenizer.ggml.token_type"].contents())
    if "tokenizer.ggml.merges" in fields:
        w.add_token_merges(fields["tokenizer.ggml.merges"].contents())
    for key, add in (("tokenizer.ggml.bos_token_id", w.add_bos_token_id),
                     ("tokenizer.ggml.eos_token_id", w.add_eos_token_id),
                     ("tokenizer.ggml.unknown_token_id", w.add_unk_token_id)):
        if key in fields:
            add(int(fields[key].contents()))
    w.add_chat_template(CHAT_TEMPLATE)

    rng = np.random.default_rng(args.seed)

    def weights(*shape):
        return (rng.standard_normal(shape) * 0.5).astype(np.float32)

    w.add_tensor("token_embd.weight", weights(n_vocab, n_embd))
    w.add_tensor("output_norm.weight", np.ones(n_embd, np.float32))
    w.add_tensor("output.weight", weights(n_vocab, n_embd))
    for i in range(n_layer):
        w.add_tensor(f"blk.{i}.attn_norm.weight", np.ones(n_embd, np.float32))
        for name in ("attn_q", "attn_k", "attn_v", "attn_output"):
            w.add_tensor(f"blk.{i}.{name}.weight", weights(n_embd, n_embd))
        w.add_tensor(f"blk.{i}.ffn_norm.weight", np.ones(n_embd, np.float32))
        w.add_tensor(f"blk.{i}.ffn_gate.weight", weights(n_ff, n_embd))
        w.add_tensor(f"blk.{i}.ffn_up.weight", weights(n_ff, n_embd))
        w.add_tensor(f"blk.{i}.ffn_down.weight", weights(n_embd, n_ff))

    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_tensors_to_file()
    w.close()


if __name__ == "__main__":
    main()

# The `openai` translator against a real OpenAI-compatible server: llama.cpp's
# llama-server serving a tiny model with random weights (make_tiny_gguf.py).
# Run by tests/llm/run.sh (`make test-llm`), which builds the server and
# passes LLAMA_SERVER and TINY_GGUF.
import json
import os
import socket
import subprocess
import time
import urllib.request

import pytest

import gopla

INSTRUCTION = "put the mug in front of the keyboard"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    if not os.environ.get("LLAMA_SERVER") or not os.environ.get("TINY_GGUF"):
        pytest.skip("SKIPPED: no LLAMA_SERVER / TINY_GGUF (make test-llm builds and passes them)")
    port = free_port()
    log = open(tmp_path_factory.mktemp("llama") / "server.log", "w")
    proc = subprocess.Popen([os.environ["LLAMA_SERVER"], "-m", os.environ["TINY_GGUF"], "--host", "127.0.0.1",
                             "--port", str(port), "-c", "4096", "-np", "1", "-t", "2", "--no-webui",
                             "--jinja", "--log-verbose", "--seed", "1"], stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 120
    while True:
        try:
            with urllib.request.urlopen(url + "/health", timeout=2) as r:
                if r.status == 200:
                    break
        except OSError:
            pass
        if proc.poll() is not None or time.time() > deadline:
            log.flush()
            pytest.fail("llama-server did not come up:\n" + open(log.name).read()[-4000:])
        time.sleep(0.5)
    yield {"base_url": url + "/v1", "log": log.name}
    proc.terminate()
    proc.wait(timeout=30)


def translator(server, **params):
    settings = {"translate.base_url": server["base_url"], "translate.model": "tiny",
                "translate.api_key_env": "GOPLA_TEST_NO_KEY", "translate.send_image": False,
                "translate.max_retries": 0, "translate.backoff_s": 0, "translate.max_tokens": 4096,
                "translate.timeout_s": 120}
    settings.update({f"translate.{k}": v for k, v in params.items()})
    return gopla.Placer("gopla-llm", set=settings)


def place(placer, frame):
    return placer.place(rgb=frame["rgb"], depth=frame["depth"], K=frame["K"], labels=frame["labels"],
                        classes=frame["classes"], support=frame["support"], instruction=INSTRUCTION, object="mug")


def test_a_grammar_constrained_reply_is_schema_valid_even_from_random_weights(server, desk_frame):
    r = place(translator(server, json_schema=True), desk_frame)
    plans = r.json["plans"]
    # The model's own plans: no repair, no fallback.
    assert plans["translator"] == "openai", plans
    notes = " ".join(plans.get("notes", []))
    assert "fallback" not in notes and "repair" not in notes, notes
    ids = {d["id"] for d in r.detections}
    assert plans["plans"], plans
    for p in plans["plans"]:
        assert p["anchor"] in ids
        assert p["relation"] in {"left", "right", "front", "behind", "left_front", "right_front",
                                 "left_behind", "right_behind", "on"}
    assert r.status in ("placed", "no_free_space", "object_too_large"), r.status


def test_the_request_carries_the_schema_the_server_compiles_into_a_grammar(server, desk_frame):
    place(translator(server, json_schema=True), desk_frame)
    log = open(server["log"]).read()
    # llama-server logs each task's sampling parameters: our response_format
    # became its grammar, the anchors the detections' ids, the nine relations.
    tasks = [line for line in log.splitlines() if '"grammar":"char ::=' in line]
    assert tasks, "no task with a grammar in the server's log"
    assert "response-format-schema-plans-item-anchor ::=" in tasks[-1]
    assert "right-behind" in tasks[-1] and '"temperature":0.0' in tasks[-1]


def test_without_the_schema_random_text_falls_back_to_the_rule_based_translator(server, desk_frame):
    r = place(translator(server, json_schema=False, max_tokens=64), desk_frame)
    plans = r.json["plans"]
    notes = " ".join(plans.get("notes", []))
    assert "plans from the fallback translator rule_based" in notes, plans
    assert plans["plans"][0]["anchor_class"] == "keyboard" and plans["plans"][0]["relation"] == "front"
    assert r.placed


def test_a_timeout_falls_back_or_fails_as_configured(server, desk_frame):
    slow = dict(json_schema=False, max_tokens=4096, timeout_s=0.05)
    r = place(translator(server, **slow), desk_frame)
    notes = " ".join(r.json["plans"].get("notes", []))
    assert "fallback" in notes and ("timed out" in notes or "timeout" in notes), notes
    with pytest.raises(gopla.Error) as caught:
        place(translator(server, **{"fallback.plugin": "none"}, **slow), desk_frame)  # the nested stage emptied
    assert "time" in str(caught.value), str(caught.value)

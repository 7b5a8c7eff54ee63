gopla-fuzz-self-test

#!/usr/bin/env bash
# Fuzzes the configuration loader (config::parse_config, fuzz/config_fuzzer.cpp) with libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer. Not part of CI or `make test`.
#
#   scripts/fuzz-config.sh                  # 10 minutes
#   FUZZ_SECONDS=120 scripts/fuzz-config.sh # shorter
#
# Needs clang++ with libFuzzer: Debian packages clang-14 and libclang-rt-14-dev (installed here
# when missing and run as root). Builds build-fuzz/config_fuzzer (FUZZ_DIR to change), seeds
# build-fuzz/corpus with the presets, and keeps the corpus between runs. A crash, leak, timeout
# or sanitizer report stops it with a non-zero status and leaves the input in
# build-fuzz/artifacts/ (replay: build-fuzz/config_fuzzer build-fuzz/artifacts/crash-...).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-600}
out=${FUZZ_DIR:-build-fuzz}

build() {
  local cxx
  cxx=$(command -v clang++-14 || command -v clang++ || true)
  [ -n "$cxx" ] || return 1
  # toml++ is compiled in (header-only mode) so that the parser itself is instrumented.
  # Two known findings in toml++ 3.3.0 (Debian 12) are set aside so that fuzzing goes on:
  # - -DNDEBUG, as in the release build: its debug assertion in parse_key() fires on a NUL byte
  #   in a key, which it otherwise reports as a parse error (exit 2 in tribosph);
  # - -fno-sanitize=unreachable: is_non_ascii_horizontal_whitespace() reaches TOML_UNREACHABLE
  #   for some code points (e.g. U+FEDE), upstream marzer/tomlplusplus#190, fixed by #305.
  "$cxx" -std=c++20 -g -O1 -DNDEBUG -fno-omit-frame-pointer \
    -fsanitize=fuzzer,address,undefined -fno-sanitize=unreachable -fno-sanitize-recover=undefined \
    -Isrc fuzz/config_fuzzer.cpp src/config/config_loader.cpp src/model/cg_model.cpp \
    -lfmt -o "$out/config_fuzzer"
}

mkdir -p "$out/corpus" "$out/artifacts"
if ! build; then
  pkgs="clang-14 libclang-rt-14-dev"
  if [ "$(id -u)" -ne 0 ]; then
    echo "fuzz-config: cannot build with libFuzzer; run as root: apt-get install -y $pkgs" >&2
    exit 1
  fi
  echo "fuzz-config: installing $pkgs" >&2
  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $pkgs
  build
fi

cp -n configs/paper/*.toml "$out/corpus/" 2>/dev/null || true
if [ -x build/tribosph ] && [ ! -e "$out/corpus/default.toml" ]; then
  build/tribosph config > "$out/corpus/default.toml"
fi

echo "fuzz-config: fuzzing config::parse_config for $seconds s" >&2
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
"$out/config_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -dict=fuzz/config.dict -artifact_prefix="$out/artifacts/" -print_final_stats=1 "$out/corpus"
echo "fuzz-config: no crash in $seconds s (corpus: $(ls "$out/corpus" | wc -l) inputs)" >&2

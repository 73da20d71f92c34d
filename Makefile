# The README's two commands: `make demo` and `make test`.
.PHONY: demo test studio setup build release asan fuzz bench gallery format clean

setup:
	@bash scripts/setup-debian

release: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release

build: setup
	@cmake --preset dev >/dev/null
	@cmake --build --preset dev

asan: setup
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan

# Maps the built-in fabrics onto the built-in sample photo and drapes the
# built-in dress on the built-in avatar; results go to out/demo/.
demo: release
	@./build/release/src/cli/toile demo -o out/demo

# Builds the desktop app (release) and starts it; DOC=look.xml opens a document.
studio: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release --target toile-studio
	@./build/release/src/studio/toile-studio $(DOC)

# Every test through CTest in the dev build, then the same tests under ASan +
# UBSan but those labelled slow (whole drapes; the sanitizer build leaves out
# the studio), then every reader's libFuzzer target for 10 s so that
# regressions show; the time of each phase is printed at the end
# (scripts/test).
test:
	@bash scripts/test

# Every reader's libFuzzer target for FUZZ_SECONDS each (default 60), from
# the ASan + UBSan build (clang; tests/fuzz, scripts/fuzz).
fuzz: asan
	@bash scripts/fuzz

bench: release
	@bash scripts/run-benchmarks

# Every dataset pattern and sample draped on every body: contact sheets in
# docs/images/gallery/ and docs/gallery.md (bench/gallery.cpp; minutes).
gallery: release
	@./build/release/bench/drape_gallery docs

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf build out

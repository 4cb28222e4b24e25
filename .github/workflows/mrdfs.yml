# mrdfs-verify on GitHub Actions (docs/ci.md explains every step).
#
#   test       the suite: scripts/install-deps && scripts/test (every ctest label but slow)
#   sweep      the default sweep in 2 shards (a job matrix), each against its pinned
#              baseline: only a change from the known findings fails it; JUnit and the
#              HTML report of each shard are uploaded
#   certify    certification of an implementation: the Python example of examples/python,
#              live over JSON Lines, on every small tree and graph
#   findings   the findings page as HTML (every counterexample animated), an artifact
#
# Exit codes of mrdfs (README): 0 holds / agrees with the baseline, 1 a counterexample, a
# failed certification or a difference from the baseline, 2 bad usage or input,
# 3 incomplete (a limit was hit). Every one but 0 fails its step.
name: mrdfs

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 40
    steps:
      - uses: actions/checkout@v4
      - name: Install the packages (Debian, npm)
        run: scripts/install-deps
      - name: Build and run the tests (release preset, every label but slow)
        run: scripts/test release
      - name: Keep the test log
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: ctest-log
          path: build/release/Testing/Temporary/LastTest.log
          if-no-files-found: ignore

  sweep:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 30
    strategy:
      fail-fast: false
      matrix:
        shard: [0, 1]
    env:
      SHARDS: 2
    steps:
      - uses: actions/checkout@v4
      - name: Install the packages
        run: scripts/install-deps
      - name: Build mrdfs
        run: |
          cmake --preset release
          cmake --build --preset release --target mrdfs
      - name: Verify shard ${{ matrix.shard }} of ${{ env.SHARDS }} against its baseline
        run: |
          mkdir -p out
          build/release/cli/mrdfs verify --shard ${{ matrix.shard }}/$SHARDS \
            --baseline docs/baselines/default-shard-${{ matrix.shard }}-of-$SHARDS.json \
            --json out/report.json --junit out/junit.xml --html out/report.html \
            --counterexamples out/counterexamples
      - name: Upload the report, JUnit and counterexamples
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: sweep-shard-${{ matrix.shard }}
          path: out/

  certify:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - name: Install the packages
        run: scripts/install-deps
      - name: Build mrdfs
        run: |
          cmake --preset release
          cmake --build --preset release --target mrdfs
      - name: Certify the example implementation (examples/python)
        run: |
          mkdir -p out
          build/release/cli/mrdfs certify --exec "python3 examples/python/mrdfs_robots.py" \
            trees:e=1..8 graphs:n=1..5 --robots 1..3 --orders sample --max-runs 4 --json out/certificate.json
      - name: Upload the certificate
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: certificate
          path: out/

  findings:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - name: Install the packages
        run: scripts/install-deps
      - name: Build mrdfs
        run: |
          cmake --preset release
          cmake --build --preset release --target mrdfs
      - name: Write the findings as HTML
        run: |
          mkdir -p build/artifacts
          build/release/cli/mrdfs findings docs/findings/verify.json --variants docs/findings/variants.json \
            --proofs docs/findings/prove.json --html build/artifacts/findings.html --out build/artifacts/findings.md
      - uses: actions/upload-artifact@v4
        with:
          name: findings-html
          path: build/artifacts/

# An image for the render farm: Node, Debian's Chromium and ffmpeg, and Inbetween with its
# dependencies. Build from the repository root: docker build -f deploy/Dockerfile -t inbetween-render .
FROM node:20-bookworm-slim
RUN apt-get update && apt-get install -y --no-install-recommends chromium ffmpeg fonts-dejavu-core \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY . .
# npm ci starts from an empty node_modules, whatever the build context held.
RUN npm ci --no-audit --no-fund
# Build the export page into the image once, so no pod spends time building it.
RUN npx inbetween render src/cli/fixtures/minimal.inbetween.json -o /tmp/warm-up.mp4 --size 64x64 --quiet && rm /tmp/warm-up.mp4
ENTRYPOINT ["/app/deploy/render-part.sh"]

import { defineConfig } from 'vite';

// The editor is a plain single-page app: index.html + src/main.ts.
// `scenes/` is served as static files so the File ▸ Open sample menu and the
// start-up scene can fetch them (see publicDir below and src/main.ts).
export default defineConfig({
  server: { open: false },
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 2000 },
});

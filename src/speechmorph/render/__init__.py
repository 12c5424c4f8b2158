"""Post-processing and rendering (thesis chapter 8): camera noise, compositing, mp4 output."""

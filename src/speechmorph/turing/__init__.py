"""Visual Turing tests (thesis chapter 10): stimuli, trial lists, the browser experiment, analysis."""

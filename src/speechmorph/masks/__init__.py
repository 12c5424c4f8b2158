"""Head, mouth, eye and background masks (thesis figure 5-1), derived with no manual work."""

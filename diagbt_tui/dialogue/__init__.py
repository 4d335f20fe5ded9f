"""The session turn loop: questions, teaching, live edits, transcripts."""

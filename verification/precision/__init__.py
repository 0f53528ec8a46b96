"""Speed against error of every numerical method: the `granaudit precision` document
(document.py) and its studies, one module each."""

"""The ground floor: the atomic writer and the result cache, used by every floor above."""

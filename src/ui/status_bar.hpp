// The status bar (the paper's section 4: "what result your current action has done and ... advice
// on what is wrong"): one message about the last action and one piece of advice for the next step.
#pragma once

#include <string>

namespace mp {

enum class Severity { info, warning, error };

// What an action tells the user. `text` says what happened ("Added point 4"); `advice` says what
// to do next ("Bezier: 2 more points complete the next segment"); either may be empty.
struct StatusMessage {
    std::string text;
    std::string advice;
    Severity severity = Severity::info;
};

inline StatusMessage info_message(std::string text, std::string advice = {}) {
    return {std::move(text), std::move(advice), Severity::info};
}
inline StatusMessage warning_message(std::string text, std::string advice = {}) {
    return {std::move(text), std::move(advice), Severity::warning};
}
inline StatusMessage error_message(std::string text, std::string advice = {}) {
    return {std::move(text), std::move(advice), Severity::error};
}

class StatusBar {
public:
    // Replaces the message. An empty advice keeps the standing advice (set_advice) on screen.
    void set(StatusMessage message, double now);
    // The standing advice for the current state of the document, shown when the last message has
    // none of its own (the editor refreshes it every frame from the scene).
    void set_advice(std::string advice) { m_standing_advice = std::move(advice); }

    const StatusMessage& message() const { return m_message; }
    // The advice on screen: the message's own, else the standing advice.
    const std::string& advice() const;

    // Draws the bar as a window filling the rectangle (logical pixels). The message fades from its
    // severity colour to the normal text colour over a few seconds so a new message is noticed.
    void draw(float x, float y, float width, float height, double now) const;

private:
    StatusMessage m_message;
    std::string m_standing_advice;
    double m_time = -1e9;
};

} // namespace mp
